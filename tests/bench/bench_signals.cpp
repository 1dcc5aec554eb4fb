// Cost of the signal graph against the same callbacks called directly, per signal of a chain of
// 1000 (the targets: at most 1.2x the direct calls, below 20 ns of overhead per signal).
#include <benchmark/benchmark.h>

#include "collecting_reporter.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <sot/pool.hpp>
#include <sot/scheduler.hpp>

#include "feedback_controller.hpp"
#include "inverted_pendulum.hpp"
#include "pendulum_model.hpp"

using sot::bench::CollectingReporter;

namespace {

using sot::Input;
using sot::Output;
using sot::Time;
using sot::Vector;

constexpr int kChain = 1000;
constexpr int kVectorSize = 6;
constexpr double kPeriod = 1e-3;
constexpr int kPendulumPairs = 50;

// ---------------------------------------------------------------------------------------------
// Payloads: the source writes t * 1e-3, every next signal transforms the previous one.

template <class T>
struct Payload;

template <>
struct Payload<double> {
  static constexpr const char* kName = "double";
  static typename Output<double>::Function source() {
    return [](double& y, Time t) { y = static_cast<double>(t) * 1e-3; };
  }
  template <class Read>
  static typename Output<double>::Function step(Read read) {
    return [read](double& y, Time t) { y = read(t) + 1.0; };
  }
  static double first(const double& v) { return v; }
};

template <>
struct Payload<Vector> {
  static constexpr const char* kName = "vec6";
  static typename Output<Vector>::Function source() {
    return [](Vector& y, Time t) { y.setConstant(kVectorSize, static_cast<double>(t) * 1e-3); };
  }
  template <class Read>
  static typename Output<Vector>::Function step(Read read) {
    return [read, c = offset()](Vector& y, Time t) { y = 0.5 * read(t) + c; };
  }
  static double first(const Vector& v) { return v.coeff(0); }
  static Vector offset() { return Vector::LinSpaced(kVectorSize, 0.1, 0.6); }
};

// ---------------------------------------------------------------------------------------------
// Graph variants.

template <class T>
class Source : public sot::Entity {
 public:
  explicit Source(const std::string& name) : Entity(name) {}
  Output<T>& out() { return out_; }

 private:
  Output<T> out_{this, "out", Payload<T>::source(), {}, sot::Recompute::EveryTick};
};

/// One input, one output: a real graph's one-in one-out entity.
template <class T>
class Stage : public sot::Entity {
 public:
  explicit Stage(const std::string& name) : Entity(name) {
    out_.setFunction(Payload<T>::step([this](Time t) -> const T& { return in_(t); }), {&in_});
  }
  Input<T>& in() { return in_; }
  Output<T>& out() { return out_; }

 private:
  Input<T> in_{this, "in"};
  Output<T> out_{this, "out"};
};

/// One entity holding the whole chain, each output reading the previous output directly.
template <class T>
class Stack : public sot::Entity {
 public:
  explicit Stack(const std::string& name) : Entity(name) {
    outs_.push_back(std::make_unique<Output<T>>(this, "s0", Payload<T>::source(),
                                                std::initializer_list<sot::SignalBase*>{},
                                                sot::Recompute::EveryTick));
    for (int i = 1; i < kChain; ++i) {
      Output<T>* prev = outs_.back().get();
      outs_.push_back(std::make_unique<Output<T>>(
          this, "s" + std::to_string(i),
          Payload<T>::step([prev](Time t) -> const T& { return (*prev)(t); }),
          std::initializer_list<sot::SignalBase*>{prev}));
    }
  }
  Output<T>& last() { return *outs_.back(); }

 private:
  std::vector<std::unique_ptr<Output<T>>> outs_;
};

/// A compiled chain and its clock. Built once per process and shared by the benchmarks: plugging
/// a long chain is slow (see the report on SignalBase::checkNoCycle).
template <class T>
struct Chain {
  sot::Pool pool;
  sot::Scheduler scheduler{pool};
  Output<T>* last = nullptr;
  Time now = 0;

  void finish(Output<T>& end) {
    last = &end;
    scheduler.addSignal(end);
    scheduler.compile();
  }
};

template <class T>
std::unique_ptr<Chain<T>> buildEntityChain() {
  auto chain = std::make_unique<Chain<T>>();
  auto& src = static_cast<Source<T>&>(chain->pool.add(std::make_unique<Source<T>>("src")));
  Output<T>* prev = &src.out();
  for (int i = 1; i < kChain; ++i) {
    auto& stage = static_cast<Stage<T>&>(
        chain->pool.add(std::make_unique<Stage<T>>("stage" + std::to_string(i))));
    stage.in().plug(*prev);
    prev = &stage.out();
  }
  chain->finish(*prev);
  return chain;
}

template <class T>
std::unique_ptr<Chain<T>> buildStackChain() {
  auto chain = std::make_unique<Chain<T>>();
  auto& stack = static_cast<Stack<T>&>(chain->pool.add(std::make_unique<Stack<T>>("stack")));
  chain->finish(stack.last());
  return chain;
}

enum class Topology { Entities, OneEntity };

const char* topologyName(Topology topo) {
  return topo == Topology::Entities ? "entities" : "one_entity";
}

template <class T>
Chain<T>& sharedChain(Topology topo) {
  static std::unique_ptr<Chain<T>> entities;
  static std::unique_ptr<Chain<T>> stack;
  auto& chain = topo == Topology::Entities ? entities : stack;
  if (!chain) chain = topo == Topology::Entities ? buildEntityChain<T>() : buildStackChain<T>();
  return *chain;
}

/// The baseline: the same kind of std::function, called in the same order, each writing its own
/// slot and reading the previous one.
template <class T>
struct DirectChain {
  std::vector<T> slots = std::vector<T>(kChain);
  std::vector<typename Output<T>::Function> fns;
  Time now = 0;

  DirectChain() {
    fns.push_back(Payload<T>::source());
    for (int i = 1; i < kChain; ++i) {
      const T* prev = &slots[i - 1];
      fns.push_back(Payload<T>::step([prev](Time) -> const T& { return *prev; }));
    }
  }
  void run(Time t) {
    for (int i = 0; i < kChain; ++i) fns[i](slots[i], t);
  }
};

// ---------------------------------------------------------------------------------------------
// Chain benchmarks.

void setPerSignal(benchmark::State& state) {
  state.counters["ns_per_signal"] = benchmark::Counter(
      kChain, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

template <class T>
void benchScheduler(benchmark::State& state, Topology topo) {
  Chain<T>& chain = sharedChain<T>(topo);
  for (auto _ : state) {
    if (!chain.scheduler.tick(++chain.now, kPeriod)) {
      state.SkipWithError(chain.scheduler.fault());
      break;
    }
    benchmark::DoNotOptimize(chain.last->value());
  }
  setPerSignal(state);
}

template <class T>
void benchLazy(benchmark::State& state, Topology topo) {
  Chain<T>& chain = sharedChain<T>(topo);
  for (auto _ : state) benchmark::DoNotOptimize((*chain.last)(++chain.now));
  setPerSignal(state);
}

template <class T>
void benchDirect(benchmark::State& state) {
  DirectChain<T> direct;
  for (auto _ : state) {
    direct.run(++direct.now);
    benchmark::DoNotOptimize(direct.slots.back());
  }
  setPerSignal(state);
}

// Reads at the time of the last computation: what every consumer of a shared signal pays.
template <class T>
void benchUpToDateRead(benchmark::State& state) {
  Chain<T>& chain = sharedChain<T>(Topology::Entities);
  const Time t = ++chain.now;
  (*chain.last)(t);
  for (auto _ : state) {
    double v = Payload<T>::first((*chain.last)(t));
    benchmark::DoNotOptimize(v);
  }
}

template <class T>
void benchUpToDateInputRead(benchmark::State& state) {
  Chain<T>& chain = sharedChain<T>(Topology::Entities);
  Input<T> in(nullptr, "probe");
  in.plug(*chain.last);
  const Time t = ++chain.now;
  in(t);
  for (auto _ : state) {
    double v = Payload<T>::first(in(t));
    benchmark::DoNotOptimize(v);
  }
}

template <class T>
void benchPlainRead(benchmark::State& state) {
  DirectChain<T> direct;
  direct.run(1);
  const T& ref = direct.slots.back();
  for (auto _ : state) {
    double v = Payload<T>::first(ref);
    benchmark::DoNotOptimize(v);
  }
}

// ---------------------------------------------------------------------------------------------
// A 100-entity graph of tutorial entities: 50 pendulums, each with its feedback controller.
// Zero gains: the pendulums swing undamped, so states never decay into slow denormals.

struct PendulumGraph {
  sot::Pool pool;
  sot::Scheduler scheduler{pool};
  std::vector<sot::tutorial::InvertedPendulum*> pendulums;
  Time now = 0;

  PendulumGraph() {
    for (int i = 0; i < kPendulumPairs; ++i) {
      const std::string id = std::to_string(i);
      auto& ip = static_cast<sot::tutorial::InvertedPendulum&>(
          pool.add(std::make_unique<sot::tutorial::InvertedPendulum>("ip" + id)));
      pool.add(std::make_unique<sot::tutorial::FeedbackController>("k" + id));
      pool.plug("ip" + id + ".state", "k" + id + ".state");
      pool.plug("k" + id + ".force", "ip" + id + ".force");
      ip.signal("state").setValue(initialState(i));
      pendulums.push_back(&ip);
    }
    scheduler.compile();
  }
  static Vector initialState(int i) {
    Vector s = Vector::Zero(4);
    s(1) = 0.05 + 0.001 * i;
    return s;
  }
};

void benchPendulumGraph(benchmark::State& state) {
  PendulumGraph graph;
  for (auto _ : state) {
    if (!graph.scheduler.tick(++graph.now, kPeriod)) {
      state.SkipWithError(graph.scheduler.fault());
      break;
    }
  }
  benchmark::DoNotOptimize(graph.pendulums.back()->signal("state").peek());
  state.counters["ns_per_entity"] =
      benchmark::Counter(2 * kPendulumPairs, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
}

// The same arithmetic without the graph: force = -k . x, then one RK4 step.
void benchPendulumDirect(benchmark::State& state) {
  const sot::tutorial::PendulumParameters params;
  std::vector<sot::tutorial::State> states;
  for (int i = 0; i < kPendulumPairs; ++i) states.emplace_back(PendulumGraph::initialState(i));
  const Vector gain = Vector::Zero(4);
  for (auto _ : state) {
    for (auto& s : states) {
      const double force = -gain.dot(s);
      s = sot::tutorial::pendulumStep(params, s, force, kPeriod);
    }
    benchmark::DoNotOptimize(states.back());
  }
  state.counters["ns_per_entity"] =
      benchmark::Counter(2 * kPendulumPairs, benchmark::Counter::kIsIterationInvariantRate |
                                                 benchmark::Counter::kInvert);
}

// ---------------------------------------------------------------------------------------------
// Registration, correctness check and the summary of ratios.

template <class T>
std::string chainName(const char* variant) {
  return std::string("chain/") + Payload<T>::kName + "/" + variant;
}

template <class T>
std::string chainName(Topology topo, const char* mode) {
  return std::string("chain/") + Payload<T>::kName + "/" + topologyName(topo) + "/" + mode;
}

template <class T>
void registerPayload() {
  using benchmark::RegisterBenchmark;
  RegisterBenchmark(chainName<T>("direct").c_str(), benchDirect<T>);
  for (Topology topo : {Topology::Entities, Topology::OneEntity}) {
    RegisterBenchmark(chainName<T>(topo, "scheduler").c_str(), benchScheduler<T>, topo);
    RegisterBenchmark(chainName<T>(topo, "lazy").c_str(), benchLazy<T>, topo);
  }
  RegisterBenchmark((std::string("read/") + Payload<T>::kName + "/plain_reference").c_str(),
                    benchPlainRead<T>);
  RegisterBenchmark((std::string("read/") + Payload<T>::kName + "/up_to_date_output").c_str(),
                    benchUpToDateRead<T>);
  RegisterBenchmark((std::string("read/") + Payload<T>::kName + "/up_to_date_input").c_str(),
                    benchUpToDateInputRead<T>);
}

/// The graph must compute what the direct calls compute, or the comparison means nothing.
template <class T>
bool checkSameResult(Topology topo) {
  Chain<T>& chain = sharedChain<T>(topo);
  DirectChain<T> direct;
  const Time t = ++chain.now;
  if (!chain.scheduler.tick(t, kPeriod)) return false;
  direct.run(t);
  const double got = Payload<T>::first(chain.last->value());
  const double want = Payload<T>::first(direct.slots.back());
  if (got == want) return true;
  std::fprintf(stderr, "%s/%s: graph computed %.17g, direct calls %.17g\n", Payload<T>::kName,
               topologyName(topo), got, want);
  return false;
}

template <class T>
void printSummary(const CollectingReporter& rep) {
  const double direct = rep.median(chainName<T>("direct"));
  if (direct <= 0.0) return;
  for (Topology topo : {Topology::Entities, Topology::OneEntity}) {
    for (const char* mode : {"scheduler", "lazy"}) {
      const double graph = rep.median(chainName<T>(topo, mode));
      if (graph <= 0.0) continue;
      const double ratio = graph / direct;
      const double overhead = (graph - direct) / kChain;
      std::printf("%-7s %-11s %-10s %9.2f %9.2f %8.2fx %10.2f   %-6s %s\n", Payload<T>::kName,
                  topologyName(topo), mode, direct / kChain, graph / kChain, ratio, overhead,
                  ratio <= 1.2 ? "met" : "MISSED", overhead < 20.0 ? "met" : "MISSED");
    }
  }
}

void printSummary(const CollectingReporter& rep) {
  std::printf(
      "\nPer signal, chain of %d (CPU time, median of repetitions). Targets: <= 1.2x "
      "direct and < 20 ns overhead.\n",
      kChain);
  std::printf("%-7s %-11s %-10s %9s %9s %9s %10s   %-6s %s\n", "payload", "topology", "mode",
              "direct", "graph", "ratio", "overhead", "<=1.2x", "<20ns");
  std::printf("%-7s %-11s %-10s %9s %9s %9s %10s\n", "", "", "", "ns", "ns", "", "ns");
  printSummary<double>(rep);
  printSummary<Vector>(rep);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  for (Topology topo : {Topology::Entities, Topology::OneEntity}) {
    if (!checkSameResult<double>(topo) || !checkSameResult<Vector>(topo)) return 1;
  }
  registerPayload<double>();
  registerPayload<Vector>();
  benchmark::RegisterBenchmark("graph100/pendulums/scheduler", benchPendulumGraph);
  benchmark::RegisterBenchmark("graph100/pendulums/direct", benchPendulumDirect);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter);
  benchmark::Shutdown();
  return 0;
}
