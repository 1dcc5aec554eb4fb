#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <sot/json.hpp>
#include <sot/runtime.hpp>

#include "options.hpp"
#include "serve.hpp"
#include "session.hpp"

namespace sot::cli {

namespace {

const char* const kRunHelp =
    R"(usage: sot run DEPLOYMENT.json [--port 8080] [--bind 127.0.0.1] [--token T] [--static DIR]
                               [--allow-origin ORIGINS] [--paused] [--print SIGS]
                               [--duration S] [--no-server]
       sot run DEPLOYMENT.json --ticks N [--print ENT.SIG[,ENT.SIG...]]

Loads a deployment and runs its control loop.

Real time (without --ticks): the loop ticks at the deployment's period against the monotonic
clock until SIGINT (Ctrl-C) or SIGTERM, or for --duration seconds, then prints the loop
statistics. --paused starts it paused. --print prints the named signals once per second, as
the JSON lines below. The API server (docs/protocol.md) and the dashboard listen on --bind
(127.0.0.1) and --port (8080; 0 picks a free port): it prints `token: T` (when --token is not
given, a random one) and `listening: http://HOST:PORT/` once ready. Writes need the token; bound
to an address other than loopback, every call needs it. Browsers are refused unless the page
comes from the server itself or from an origin listed by --allow-origin (comma-separated, e.g.
https://proxy.example). The dashboard comes from share/sot/dashboard/ beside libsot's lib/;
--static serves it from another folder. --no-server runs the loop alone.

Batch (--ticks N): no wall clock; computes ticks 0 to N-1 as fast as possible and prints, after
each, one JSON line
  {"tick": k, "time": t, "values": {"ent.sig": value, ...}}
for the signals named by --print (computed at every tick): the values once tick k is computed,
time being k * period (a stored state is already integrated over tick k). The same deployment
gives the same bytes on every run.

A fault (an entity that cannot compute: a wrong size, a non-finite value) is latched: the clock
goes on, ticks are still counted and printed, but no signal is computed and each device runs
its safe action (the kinematic Device holds its state). It is printed on stderr.

Exit 0 on success, 3 when a fault was latched during the run (batch or real time), 2 when the
deployment does not validate, 1 on an I/O error, 64 on a wrong command line (an unknown --print
signal included).
)";

using Printed = std::vector<std::pair<std::string, SignalBase*>>;

/// The --print signals, added to the schedule so that they are computed at every tick.
Printed printedSignals(Graph& graph, const Options& o) {
  Printed printed;
  for (const auto& name : splitCommas(o.get("print"))) {
    try {
      SignalBase& s = graph.pool.signal(name);
      graph.scheduler.addSignal(s);
      printed.emplace_back(name, &s);
    } catch (const Error& e) {
      throw UsageError(std::string("--print: ") + e.what());
    }
  }
  try {
    graph.scheduler.compile();
  } catch (const Error& e) {
    throw UsageError(std::string("--print: ") + e.what());
  }
  return printed;
}

std::int64_t tickCount(const std::string& text) {
  std::size_t used = 0;
  long long n = -1;
  try {
    n = std::stoll(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || n < 0) {
    throw UsageError("--ticks expects a non-negative integer, got '" + text + "'");
  }
  return n;
}

/// The JSON line of one tick: {"tick": k, "time": t, "values": {...}}.
std::string tickLine(std::int64_t tick, double period, const Printed& printed) {
  nlohmann::ordered_json line;
  line["tick"] = tick;
  line["time"] = static_cast<double>(tick) * period;
  line["values"] = nlohmann::ordered_json::object();
  for (const auto& [name, s] : printed) {
    line["values"][name] = nlohmann::ordered_json(valueToJson(s->peek()));
  }
  return line.dump() + "\n";
}

int batch(std::unique_ptr<Graph> graph, const Options& o) {
  const std::int64_t ticks = tickCount(o.get("ticks"));
  const Printed printed = printedSignals(*graph, o);
  const double period = graph->period;
  Runtime runtime(std::move(graph));
  const bool ok = runtime.runBatch(ticks, [&](const Graph&, std::int64_t tick) {
    std::fputs(tickLine(tick, period, printed).c_str(), stdout);
  });
  const int written = flushed("run");
  if (!ok) {
    const Fault f = runtime.status().fault;
    std::fprintf(stderr, "sot run: fault latched at tick %lld: %s\n",
                 static_cast<long long>(f.tick), f.empty() ? "(cleared)" : faultText(f).c_str());
    return kFault;
  }
  return written;
}

void drainLog(Runtime& runtime) {
  runtime.log().drain([](const LogRecord& r) {
    std::fprintf(stderr, "[%s] tick %lld: %s\n", logLevelName(r.level),
                 static_cast<long long>(r.tick), r.text);
  });
}

void printStats(const rt::TickStatsSummary& s) {
  std::printf(
      "ticks: %llu, overruns: %llu, skipped: %llu\n"
      "compute wall us: p50 %.2f, p99 %.2f, max %.2f; cpu us: p50 %.2f, p99 %.2f, max %.2f\n",
      static_cast<unsigned long long>(s.ticks), static_cast<unsigned long long>(s.overruns),
      static_cast<unsigned long long>(s.skipped), s.wall.p50_us, s.wall.p99_us, s.wall.max_us,
      s.cpu.p50_us, s.cpu.p99_us, s.cpu.max_us);
}

/// The JSON line of the tick a snapshot was taken after.
std::string snapshotLine(const SignalSnapshot& snap, double period, const Printed& printed) {
  nlohmann::ordered_json line;
  const std::int64_t tick = snap.tick - 1;
  line["tick"] = tick;
  line["time"] = static_cast<double>(tick) * period;
  line["values"] = nlohmann::ordered_json::object();
  for (std::size_t i = 0; i < printed.size(); ++i) {
    line["values"][printed[i].first] = snap.present[i]
                                           ? nlohmann::ordered_json(valueToJson(snap.values[i]))
                                           : nlohmann::ordered_json();
  }
  return line.dump() + "\n";
}

double seconds(const std::string& text) {
  std::size_t used = 0;
  double d = -1;
  try {
    d = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(d > 0)) {
    throw UsageError("--duration expects a positive number of seconds, got '" + text + "'");
  }
  return d;
}

int realTime(std::unique_ptr<Graph> graph, const Options& o, Session& session,
             const std::string& descriptorDir) {
  const double duration = o.has("duration") ? seconds(o.get("duration")) : 0.0;
  const Printed printed = printedSignals(*graph, o);
  // The loop thread inherits this mask, so the signals reach only sigtimedwait below.
  sigset_t stopSignals;
  sigemptyset(&stopSignals);
  sigaddset(&stopSignals, SIGINT);
  sigaddset(&stopSignals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);
  const std::string name = graph->name;
  const double period = graph->period;
  Runtime runtime(std::move(graph));
  // The values printed come from a snapshot the loop publishes: reading it never waits for it.
  std::vector<std::string> names;
  for (const auto& [n, unused] : printed) names.push_back(n);
  const auto watch = names.empty() ? nullptr : runtime.watch(names);
  SignalSnapshot snapshot;
  runtime.start(o.has("paused"));
  std::unique_ptr<ApiService> api;
  if (!o.has("no-server")) {
    try {
      api = std::make_unique<ApiService>(runtime, session, o, descriptorDir);
    } catch (const Error& e) {
      std::fprintf(stderr, "sot run: %s\n", e.what());
      runtime.stop();
      return kFailure;
    }
  }
  std::printf("running: %s, period %g s%s; stop with Ctrl-C\n", name.c_str(), period,
              o.has("paused") ? ", paused" : "");
  std::fflush(stdout);
  using Clock = std::chrono::steady_clock;
  const auto start = Clock::now();
  auto nextPrint = start + std::chrono::seconds(1);
  const timespec wait{0, 100'000'000};
  while (sigtimedwait(&stopSignals, nullptr, &wait) < 0) {
    drainLog(runtime);
    const auto now = Clock::now();
    if (watch && now >= nextPrint) {
      nextPrint += std::chrono::seconds(1);
      watch->read(snapshot);
      if (snapshot.tick > 0) std::fputs(snapshotLine(snapshot, period, printed).c_str(), stdout);
      std::fflush(stdout);
    }
    if (duration > 0 && std::chrono::duration<double>(now - start).count() >= duration) break;
  }
  api.reset();
  runtime.stop();
  drainLog(runtime);
  printStats(runtime.stats());
  const RuntimeStatus st = runtime.status();
  if (!st.faulted) return kOk;
  std::fprintf(stderr, "sot run: stopped in a fault latched at tick %lld: %s\n",
               static_cast<long long>(st.fault.tick), faultText(st.fault).c_str());
  return kFault;
}

}  // namespace

int runCommand(const std::vector<std::string>& args) {
  try {
    const Options o = parseOptions(
        args, {"help", "paused", "no-server"},
        {"ticks", "print", "duration", "port", "bind", "token", "static", "allow-origin"});
    if (o.has("help")) {
      std::fputs(kRunHelp, stdout);
      return kOk;
    }
    if (o.positional.size() != 1) {
      throw UsageError("expected one DEPLOYMENT.json (see sot run --help)");
    }
    if (o.has("ticks") && (o.has("duration") || o.has("paused"))) {
      throw UsageError("--duration and --paused apply to real time; batch runs take --ticks only");
    }
    for (const char* server : {"port", "bind", "token", "static", "allow-origin", "no-server"}) {
      if (o.has("ticks") && o.has(server)) {
        throw UsageError(std::string("--") + server + " applies to real time, not to --ticks");
      }
    }
    Session session;
    auto graph = session.load(o.positional.front());
    if (!graph) return kInvalidDeployment;
    if (o.has("ticks")) return batch(std::move(graph), o);
    const std::filesystem::path dir = std::filesystem::path(o.positional.front()).parent_path();
    return realTime(std::move(graph), o, session, dir.empty() ? "." : dir.string());
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sot run: %s\n", e.what());
    return kUsage;
  }
}

}  // namespace sot::cli
