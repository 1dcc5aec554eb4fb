// The runtime's tick path allocates nothing once started: the real-time loop of the tutorial
// pendulum, the requests and control calls served between its ticks, a graph swap, and batch
// runs. alloc_counter.cpp counts every heap call of the process, so in each window the test's
// own thread does nothing that allocates either (it polls the status and sleeps).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>

#include <sot/runtime.hpp>

#include "alloc_counter.hpp"
#include "runtime_fixtures.hpp"

namespace sot::test {
namespace {

constexpr double kPeriod = 1e-3;
constexpr std::int64_t kWindowTicks = 200;

void expectNoAllocation(const AllocCount& d, const char* what) {
  EXPECT_EQ(d.news, 0u) << what;
  EXPECT_EQ(d.deletes, 0u) << what;
  EXPECT_EQ(d.mallocs, 0u) << what;
  EXPECT_EQ(d.frees, 0u) << what;
}

TEST(rt_runtime_alloc, RealTimeLoopAllocatesNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  rt.start();
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 20; })) << "warm-up";
  const std::int64_t from = rt.status().tick;
  bool reached = false;
  AllocWindow window;
  reached = waitUntil([&] { return rt.status().tick >= from + kWindowTicks; });
  const AllocCount d = window.delta();
  rt.stop();
  ASSERT_TRUE(reached);
  expectNoAllocation(d, "200 real-time ticks");
  EXPECT_FALSE(rt.status().faulted);
}

TEST(rt_runtime_alloc, RequestsAndControlBetweenTicksAllocateNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  std::unique_ptr<Graph> spare = makePendulumGraph(kPeriod, tilted(-0.1), "spare");
  const Graph* sparePtr = spare.get();
  rt.start();
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 20; })) << "warm-up";
  double force = 0.0;
  std::int64_t stepped = 0;
  bool paused = false;
  bool resumed = false;
  bool cleared = false;
  std::unique_ptr<Graph> old;
  AllocWindow window;
  force = rt.execute([](Graph& g) { return g.pool.entity("K").signal("force").peek().asDouble(); });
  paused = rt.pause();
  stepped = rt.step(3);
  resumed = rt.resume();
  cleared = rt.clearFault();
  old = rt.replaceGraph(std::move(spare));
  const rt::TickStatsSummary stats = rt.stats();
  const AllocCount d = window.delta();
  rt.stop();
  expectNoAllocation(d, "execute, pause, step, resume, clearFault, replaceGraph, stats");
  EXPECT_NE(force, 0.0);
  EXPECT_TRUE(paused);
  EXPECT_GE(stepped, 23);
  EXPECT_TRUE(resumed);
  EXPECT_TRUE(cleared);
  EXPECT_GE(stats.requests, 6u);
  ASSERT_NE(old, nullptr);
  EXPECT_EQ(old->name, "pendulum");
  EXPECT_EQ(rt.execute([](Graph& g) { return &g; }), sparePtr);
}

TEST(rt_runtime_alloc, BatchRunsAllocateNothing) {
  for (BatchTiming timing : {BatchTiming::None, BatchTiming::Wall, BatchTiming::WallAndCpu}) {
    RuntimeOptions options;
    options.batchTiming = timing;
    Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)), options);
    double sum = 0.0;
    const std::function<void(const Graph&, std::int64_t)> afterTick =
        [&sum](const Graph&, std::int64_t t) { sum += static_cast<double>(t); };
    ASSERT_TRUE(rt.runBatch(10, afterTick)) << "warm-up";
    bool ok = false;
    AllocWindow window;
    ok = rt.runBatch(kWindowTicks, afterTick);
    ok = rt.runBatch(kWindowTicks) && ok;
    const AllocCount d = window.delta();
    ASSERT_TRUE(ok);
    expectNoAllocation(d, "batch runs");
    EXPECT_EQ(rt.status().tick, 10 + 2 * kWindowTicks);
    EXPECT_EQ(sum, static_cast<double>((10 + kWindowTicks) * (9 + kWindowTicks) / 2));
  }
}

}  // namespace
}  // namespace sot::test
