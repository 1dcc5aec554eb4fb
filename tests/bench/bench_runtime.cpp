// Cost of the Runtime's batch loop per tick against the bare scheduler loop it wraps (the
// baseline: `scheduler.tick(t, period)` in a for loop, no Runtime), on an empty graph, on the
// tutorial pendulum (one pendulum and its controller) and on 50 such pairs. Every iteration
// computes kBatch ticks, so that entering a batch is amortised as it is in use. The Runtime
// adds per tick: a poll of the request queue, the tick statistics (per BatchTiming) and the
// status publication.
#include <benchmark/benchmark.h>

#include "collecting_reporter.hpp"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <sot/runtime.hpp>

#include "feedback_controller.hpp"
#include "inverted_pendulum.hpp"

using sot::bench::CollectingReporter;

namespace {

using sot::Graph;
using sot::Runtime;
using sot::Time;
using sot::Vector;

constexpr double kPeriod = 1e-3;
constexpr std::int64_t kBatch = 1000;

enum class Shape { Empty, Pendulum, Pendulums50 };

const char* shapeName(Shape shape) {
  switch (shape) {
    case Shape::Empty:
      return "empty";
    case Shape::Pendulum:
      return "pendulum";
    case Shape::Pendulums50:
      return "pendulum50";
  }
  return "?";
}

/// Pendulums with zero gains: they swing undamped, so their states never decay into slow
/// denormals however long the benchmark runs.
std::unique_ptr<Graph> makeGraph(Shape shape) {
  auto g = std::make_unique<Graph>(shapeName(shape), kPeriod);
  const int pairs = shape == Shape::Empty ? 0 : shape == Shape::Pendulum ? 1 : 50;
  for (int i = 0; i < pairs; ++i) {
    const std::string id = std::to_string(i);
    sot::Entity& ip = g->pool.add(std::make_unique<sot::tutorial::InvertedPendulum>("ip" + id));
    g->pool.add(std::make_unique<sot::tutorial::FeedbackController>("k" + id));
    g->pool.plug("ip" + id + ".state", "k" + id + ".state");
    g->pool.plug("k" + id + ".force", "ip" + id + ".force");
    Vector s = Vector::Zero(4);
    s(1) = 0.05 + 0.001 * i;
    ip.signal("state").setValue(sot::Value(s));
  }
  g->scheduler.compile();
  return g;
}

const char* timingName(sot::BatchTiming timing) {
  switch (timing) {
    case sot::BatchTiming::None:
      return "none";
    case sot::BatchTiming::Wall:
      return "wall";
    case sot::BatchTiming::WallAndCpu:
      return "wall_cpu";
  }
  return "?";
}

void setPerTick(benchmark::State& state) {
  state.counters["ns_per_tick"] = benchmark::Counter(
      kBatch, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void benchDirect(benchmark::State& state, Shape shape) {
  std::unique_ptr<Graph> g = makeGraph(shape);
  Time t = 0;
  for (auto _ : state) {
    for (std::int64_t i = 0; i < kBatch; ++i) {
      if (!g->scheduler.tick(t++, g->period)) {
        state.SkipWithError(g->scheduler.fault());
        return;
      }
    }
    benchmark::ClobberMemory();
  }
  setPerTick(state);
}

void benchRuntime(benchmark::State& state, Shape shape, sot::BatchTiming timing) {
  sot::RuntimeOptions options;
  options.batchTiming = timing;
  Runtime rt(makeGraph(shape), options);
  for (auto _ : state) {
    if (!rt.runBatch(kBatch)) {
      state.SkipWithError(faultText(rt.status().fault).c_str());
      return;
    }
    benchmark::ClobberMemory();
  }
  setPerTick(state);
}

std::string directName(Shape shape) { return std::string(shapeName(shape)) + "/direct"; }

std::string runtimeName(Shape shape, sot::BatchTiming timing) {
  return std::string(shapeName(shape)) + "/runtime_batch/" + timingName(timing);
}

/// The Runtime must compute what the bare scheduler computes, bit for bit, or the comparison
/// means nothing.
bool checkSameResult() {
  constexpr std::int64_t kTicks = 500;
  std::unique_ptr<Graph> direct = makeGraph(Shape::Pendulums50);
  for (Time t = 0; t < kTicks; ++t) {
    if (!direct->scheduler.tick(t, kPeriod)) return false;
  }
  Runtime rt(makeGraph(Shape::Pendulums50));
  if (!rt.runBatch(kTicks)) return false;
  return rt.execute([&](Graph& g) {
    for (const sot::Entity* e : g.pool.entities()) {
      if (e->findSignal("state") == nullptr) continue;
      const Vector a = e->signal("state").peek().asVector();
      const Vector b = direct->pool.entity(e->name()).signal("state").peek().asVector();
      if (a.size() != b.size() ||
          std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) !=
              0) {
        std::fprintf(stderr, "%s: the runtime and the bare scheduler differ\n", e->name().c_str());
        return false;
      }
    }
    return true;
  });
}

void printSummary(const CollectingReporter& rep) {
  std::printf(
      "\nPer tick, batch of %lld ticks (CPU time, median of repetitions). Overhead = runtime - "
      "direct.\n",
      static_cast<long long>(kBatch));
  std::printf("%-11s %-9s %10s %10s %8s %10s\n", "graph", "timing", "direct ns", "runtime ns",
              "ratio", "overhead");
  for (Shape shape : {Shape::Empty, Shape::Pendulum, Shape::Pendulums50}) {
    const double direct = rep.median(directName(shape)) / kBatch;
    if (direct <= 0.0) continue;
    for (auto timing :
         {sot::BatchTiming::None, sot::BatchTiming::Wall, sot::BatchTiming::WallAndCpu}) {
      const double runtime = rep.median(runtimeName(shape, timing)) / kBatch;
      if (runtime <= 0.0) continue;
      std::printf("%-11s %-9s %10.1f %10.1f %7.2fx %10.1f\n", shapeName(shape), timingName(timing),
                  direct, runtime, runtime / direct, runtime - direct);
    }
  }
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!checkSameResult()) return 1;
  for (Shape shape : {Shape::Empty, Shape::Pendulum, Shape::Pendulums50}) {
    benchmark::RegisterBenchmark(directName(shape).c_str(), benchDirect, shape);
    for (auto timing :
         {sot::BatchTiming::None, sot::BatchTiming::Wall, sot::BatchTiming::WallAndCpu}) {
      benchmark::RegisterBenchmark(runtimeName(shape, timing).c_str(), benchRuntime, shape, timing);
    }
  }
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter);
  benchmark::Shutdown();
  return 0;
}
