// The API server under load, against the same loop with no client (README.md):
//
//   api/idle      deploy/humanoid.json in real time (200 Hz) with the server up, no client
//   api/clients   the same with 20 WebSocket clients, each subscribed to 50 signals at 50 Hz,
//                 and signal.set of a gain over HTTP every 100 ms
//
// Each runs --api_seconds of wall time (default 5) on a fresh runtime. Reported: the loop's
// compute time per tick (wall and thread CPU, p50 and p99), the loop's time publishing
// watches after a tick, the notifications and bytes the clients received per second, and how
// many ticks after its request a gain change took effect. The summary prints the p99 ratios.
#include <benchmark/benchmark.h>

#include <api.hpp>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <server.hpp>
#include <sot/deployment.hpp>
#include <sot/live_deployment.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>
#include <string>
#include <thread>
#include <vector>

#include "../web/net_clients.hpp"

namespace {

using namespace std::chrono_literals;

double gSeconds = 5.0;
constexpr int kClients = 20;
constexpr std::size_t kSignals = 50;

struct Measured {
  sot::rt::TickStatsSummary stats;
  double messagesPerSecond = 0, bytesPerSecond = 0;
  std::int64_t worstSetTicks = 0;
  int sets = 0;
};
std::map<std::string, Measured> gResults;

struct Stack {
  sot::Factory factory;
  sot::PluginLoader plugins{factory};
  sot::DeploymentLoader loader{factory, plugins, sot::DeploymentOptions{SOT_SOURCE_DIR}};
  std::unique_ptr<sot::Runtime> runtime;
  std::unique_ptr<sot::LiveDeployment> live;
  std::unique_ptr<sot::api::Dispatcher> dispatcher;
  std::unique_ptr<sot::web::Server> server;

  Stack() {
    runtime = std::make_unique<sot::Runtime>(
        loader.loadFile(std::string(SOT_SOURCE_DIR) + "/deploy/humanoid.json"));
    runtime->start();
    live = std::make_unique<sot::LiveDeployment>(*runtime, loader, factory);
    sot::api::ApiOptions o;
    o.token = "bench";
    dispatcher = std::make_unique<sot::api::Dispatcher>(*runtime, *live, factory, o);
    sot::web::ServerOptions so;
    so.port = 0;
    server = std::make_unique<sot::web::Server>(*dispatcher, so);
    server->start();
  }
  ~Stack() {
    server->stop();
    runtime->stop();
  }
  /// The first kSignals outputs of the graph, as "entity.signal".
  std::vector<std::string> outputs() {
    return runtime->execute([](sot::Graph& g) {
      std::vector<std::string> out;
      for (const sot::Entity* e : g.pool.entities()) {
        for (const sot::SignalBase* s : e->signals()) {
          if (s->direction() == sot::Direction::Out && out.size() < kSignals) {
            out.push_back(s->fullName());
          }
        }
      }
      return out;
    });
  }
};

std::string subscribeRequest(const std::vector<std::string>& signals) {
  std::string list;
  for (const auto& s : signals) list += (list.empty() ? "\"" : ", \"") + s + "\"";
  return R"({"jsonrpc": "2.0", "method": "signal.subscribe", "params": {"signals": [)" + list +
         R"(], "rate_hz": 50}, "id": 1})";
}

/// The gain change's delay: the first tick that saw it, counted from the tick the loop was to
/// compute next when the request was sent (0: that very tick).
std::int64_t setGain(Stack& s, int port, double gain) {
  const std::int64_t before = s.runtime->status().tick;
  const std::string body =
      R"({"jsonrpc": "2.0", "method": "signal.set", "params": {"signal": "right_hand.controlGain", "value": )" +
      std::to_string(gain) + R"(}, "id": 2})";
  const auto reply = sot::test::rpc(port, body, "bench");
  const std::size_t at = reply.body.find("\"tick\":");
  if (at == std::string::npos) return -1;
  return std::atoll(reply.body.c_str() + at + 7) - before;
}

void benchApi(benchmark::State& state, int clients) {
  for (auto _ : state) {
    Stack s;
    const int port = s.server->port();
    const std::vector<std::string> signals = s.outputs();
    std::vector<std::unique_ptr<sot::test::WsClient>> ws;
    for (int i = 0; i < clients; ++i) {
      ws.push_back(std::make_unique<sot::test::WsClient>(port, "/api"));
      ws.back()->send(subscribeRequest(signals));
      ws.back()->reply(1, 5000ms);
    }
    Measured m;
    std::uint64_t messages = 0, bytes = 0;
    const auto start = std::chrono::steady_clock::now();
    const auto end = start + std::chrono::duration<double>(gSeconds);
    while (std::chrono::steady_clock::now() < end) {
      std::this_thread::sleep_for(100ms);
      for (auto& c : ws) {
        for (const std::string& text : c->drain()) {
          ++messages;
          bytes += text.size();
        }
      }
      if (clients > 0) {
        m.worstSetTicks = std::max(m.worstSetTicks, setGain(s, port, 5.0 + 0.01 * m.sets));
        ++m.sets;
      }
    }
    const double elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    m.stats = s.runtime->stats();
    m.messagesPerSecond = static_cast<double>(messages) / elapsed;
    m.bytesPerSecond = static_cast<double>(bytes) / elapsed;
    state.SetIterationTime(elapsed);
    state.counters["p99_wall_us"] = m.stats.wall.p99_us;
    state.counters["p99_cpu_us"] = m.stats.cpu.p99_us;
    state.counters["msgs_per_s"] = m.messagesPerSecond;
    state.counters["MB_per_s"] = m.bytesPerSecond / 1e6;
    gResults[clients > 0 ? "clients" : "idle"] = m;
  }
}

void printSummary() {
  if (gResults.count("idle") == 0 || gResults.count("clients") == 0) return;
  const Measured& idle = gResults["idle"];
  const Measured& busy = gResults["clients"];
  std::printf("\nThe loop of deploy/humanoid.json (200 Hz), %.1f s each, us per tick\n", gSeconds);
  std::printf("  %-28s %10s %10s %10s %10s\n", "", "wall p50", "wall p99", "cpu p50", "cpu p99");
  for (const auto& [name, m] : {std::pair{"idle (server, no client)", &idle},
                                std::pair{"20 clients x 50 signals", &busy}}) {
    std::printf("  %-28s %10.1f %10.1f %10.1f %10.1f\n", name, m->stats.wall.p50_us,
                m->stats.wall.p99_us, m->stats.cpu.p50_us, m->stats.cpu.p99_us);
  }
  std::printf("Ratios, loaded / idle (target: p99 within 10 %%)\n");
  std::printf("  %-28s %6.3fx\n", "wall p99", busy.stats.wall.p99_us / idle.stats.wall.p99_us);
  std::printf("  %-28s %6.3fx\n", "cpu p99", busy.stats.cpu.p99_us / idle.stats.cpu.p99_us);
  std::printf("Streaming\n");
  std::printf("  %-28s %10.0f (%d clients x 50 Hz = %d expected)\n", "notifications per s",
              busy.messagesPerSecond, kClients, kClients * 50);
  std::printf("  %-28s %10.2f MB/s\n", "bytes", busy.bytesPerSecond / 1e6);
  std::printf("  %-28s p50 %.1f us, p99 %.1f us per tick\n", "loop publishing watches",
              busy.stats.publish.p50_us, busy.stats.publish.p99_us);
  std::printf("  %-28s %lld tick(s) after the next one (target <= 2), over %d changes\n",
              "gain change takes effect", static_cast<long long>(busy.worstSetTicks), busy.sets);
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<char*> args;
  for (int i = 0; i < argc; ++i) {
    if (std::strncmp(argv[i], "--api_seconds=", 14) == 0) {
      gSeconds = std::atof(argv[i] + 14);
    } else {
      args.push_back(argv[i]);
    }
  }
  int n = static_cast<int>(args.size());
  benchmark::Initialize(&n, args.data());
  if (benchmark::ReportUnrecognizedArguments(n, args.data())) return 1;
  benchmark::RegisterBenchmark("api/idle", benchApi, 0)
      ->Iterations(1)
      ->UseManualTime()
      ->Unit(benchmark::kSecond);
  benchmark::RegisterBenchmark("api/clients", benchApi, kClients)
      ->Iterations(1)
      ->UseManualTime()
      ->Unit(benchmark::kSecond);
  benchmark::RunSpecifiedBenchmarks();
  printSummary();
  benchmark::Shutdown();
  return 0;
}
