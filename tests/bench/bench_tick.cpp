// A whole tick of the default deployment (deploy/humanoid.json on the adult humanoid, nv 36:
// the robot's kinematics, six features and tasks, the SOT under joint limits, the device)
// through the graph, against the same computations called directly (direct_humanoid.cpp):
//
//   tick/graph    Scheduler::tick on the loaded graph, with the real plugins
//   tick/runtime  the same through Runtime::runBatch (request polling, tick statistics)
//   tick/direct   DirectHumanoid::tick: the same library calls, no signals, each quantity
//                 computed once
//   part/prepare  the direct tick's target, kinematics, tasks and limits (the breakdown)
//   part/solve    the direct tick's solve, warm-started (the breakdown)
//
// Before timing, the graph and the direct code run 2 s of robot time side by side and must
// agree on the state and the control to 1e-9; the executable exits 1 otherwise. Each benchmark
// first runs the same 2 s, so that timing starts with the hand on its circle, past the reach.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>

#include "collecting_reporter.hpp"
#include "direct_humanoid.hpp"

namespace {

using sot::Graph;
using sot::Vector;
using sot::bench::CollectingReporter;
using sot::bench::DirectHumanoid;

constexpr std::int64_t kWarmUp = 400;
constexpr std::int64_t kRuntimeBatch = 100;

/// The plugins stay loaded for the process: graphs hold their entities.
std::unique_ptr<Graph> loadHumanoid() {
  static sot::Factory factory;
  static sot::PluginLoader plugins{factory};
  static sot::DeploymentLoader loader{factory, plugins, sot::DeploymentOptions{SOT_SOURCE_DIR}};
  return loader.loadFile(std::string(SOT_SOURCE_DIR) + "/deploy/humanoid.json");
}

Vector graphVector(const Graph& g, const char* signal) {
  return g.pool.signal(signal).peek().asVector();
}

bool tickGraph(Graph& g, std::int64_t k) { return g.scheduler.tick(k, g.period); }

bool check() {
  auto graph = loadHumanoid();
  DirectHumanoid direct(*graph);
  double worstState = 0.0, worstControl = 0.0;
  for (std::int64_t k = 0; k < kWarmUp; ++k) {
    if (!tickGraph(*graph, k)) {
      std::fprintf(stderr, "the graph faulted at tick %lld: %s\n", static_cast<long long>(k),
                   graph->scheduler.fault());
      return false;
    }
    direct.tick(k);
    worstState = std::max(
        worstState, (graphVector(*graph, "device.state") - direct.state()).cwiseAbs().maxCoeff());
    worstControl =
        std::max(worstControl,
                 (graphVector(*graph, "sot.control") - direct.control()).cwiseAbs().maxCoeff());
  }
  std::printf("graph against direct over %lld ticks: state %.2e, control %.2e (tolerance 1e-9)\n",
              static_cast<long long>(kWarmUp), worstState, worstControl);
  return worstState <= 1e-9 && worstControl <= 1e-9;
}

void benchGraph(benchmark::State& state) {
  auto graph = loadHumanoid();
  std::int64_t k = 0;
  for (; k < kWarmUp; ++k) tickGraph(*graph, k);
  for (auto _ : state) {
    if (!tickGraph(*graph, k++)) {
      state.SkipWithError(graph->scheduler.fault());
      return;
    }
    benchmark::ClobberMemory();
  }
}

void benchRuntime(benchmark::State& state) {
  sot::Runtime rt(loadHumanoid());
  if (!rt.runBatch(kWarmUp)) {
    state.SkipWithError(faultText(rt.status().fault).c_str());
    return;
  }
  for (auto _ : state) {
    if (!rt.runBatch(kRuntimeBatch)) {
      state.SkipWithError(faultText(rt.status().fault).c_str());
      return;
    }
    benchmark::ClobberMemory();
  }
  state.counters["ns_per_tick"] = benchmark::Counter(
      kRuntimeBatch, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void benchDirect(benchmark::State& state) {
  auto graph = loadHumanoid();
  DirectHumanoid direct(*graph);
  std::int64_t k = 0;
  for (; k < kWarmUp; ++k) direct.tick(k);
  for (auto _ : state) {
    direct.tick(k++);
    benchmark::DoNotOptimize(direct.state().data());
    benchmark::ClobberMemory();
  }
}

/// The direct tick's parts, each repeated at one configuration (after the warm-up).
void benchPart(benchmark::State& state, bool solve) {
  auto graph = loadHumanoid();
  DirectHumanoid direct(*graph);
  std::int64_t k = 0;
  for (; k < kWarmUp; ++k) direct.tick(k);
  direct.prepare(k);
  for (auto _ : state) {
    if (solve) {
      direct.solve();
    } else {
      direct.prepare(k);
    }
    benchmark::DoNotOptimize(direct.control().data());
    benchmark::ClobberMemory();
  }
}

void printSummary(const CollectingReporter& rep) {
  const double direct = rep.median("tick/direct");
  const double graph = rep.median("tick/graph");
  const double runtime = rep.median("tick/runtime") / static_cast<double>(kRuntimeBatch);
  if (direct <= 0.0 || graph <= 0.0) return;
  std::printf("\nOne tick of deploy/humanoid.json (CPU time, median of repetitions)\n");
  std::printf("  %-14s %9.0f ns\n", "direct", direct);
  std::printf("  %-14s %9.0f ns\n", "graph", graph);
  if (runtime > 0.0) std::printf("  %-14s %9.0f ns\n", "runtime batch", runtime);
  for (const char* part : {"part/prepare", "part/solve"}) {
    const double t = rep.median(part);
    if (t > 0.0) std::printf("  %-14s %9.0f ns (%.0f %% of direct)\n", part, t, 100.0 * t / direct);
  }
  std::printf("Ratios (target: graph <= 1.2x direct)\n");
  std::printf("  %-22s %6.3fx\n", "graph / direct", graph / direct);
  if (runtime > 0.0) std::printf("  %-22s %6.3fx\n", "runtime / direct", runtime / direct);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!check()) {
    std::fprintf(stderr, "the graph and the direct code disagree: not timing\n");
    return 1;
  }
  benchmark::RegisterBenchmark("tick/direct", benchDirect);
  benchmark::RegisterBenchmark("tick/graph", benchGraph);
  benchmark::RegisterBenchmark("tick/runtime", benchRuntime);
  benchmark::RegisterBenchmark("part/prepare", benchPart, false);
  benchmark::RegisterBenchmark("part/solve", benchPart, true);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter);
  benchmark::Shutdown();
  return 0;
}
