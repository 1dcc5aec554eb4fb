// The real-time loop: pacing, the overrun policy, pause and step, stop, status snapshots.
// Timing assertions are lower bounds only: the suite runs on loaded two-core machines.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <tuple>
#include <vector>

#include <sot/error.hpp>
#include <sot/runtime.hpp>

#include "runtime_fixtures.hpp"

namespace sot::test {
namespace {

using namespace std::chrono_literals;

constexpr double kPeriod = 1e-3;
constexpr double kTolerance = 1e-12;

// ---------------------------------------------------------------------------------------------
// Real time.

TEST(rt_runtime, RealTimeAdvancesAtThePeriodAndMatchesDirectCalls) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  const auto begin = std::chrono::steady_clock::now();
  rt.start();
  EXPECT_EQ(rt.status().state, RunState::Running);
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 200; }));
  rt.stop();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  const RuntimeStatus s = rt.status();
  EXPECT_EQ(s.state, RunState::Stopped);
  EXPECT_GE(s.tick, 200);
  EXPECT_GE(wall, 0.9 * static_cast<double>(s.tick) * kPeriod) << "ticks came faster than 1 ms";
  EXPECT_EQ(s.time, static_cast<double>(s.tick) * kPeriod);
  // Computed ticks plus skipped periods are the boundaries served, plus the one that stopped.
  const rt::TickStatsSummary st = rt.stats();
  EXPECT_EQ(st.ticks, static_cast<std::uint64_t>(s.tick));
  EXPECT_EQ(static_cast<std::uint64_t>(s.boundary), st.ticks + st.skipped);
  EXPECT_EQ(st.wall.count, st.ticks);
  EXPECT_EQ(st.cpu.count, st.ticks);
  EXPECT_GT(st.wall.p50_us, 0.0);
  EXPECT_LE(st.wall.p50_us, st.wall.p99_us);
  EXPECT_LE(st.wall.p99_us, st.wall.max_us * (1.0 + 1.0 / 128));
  EXPECT_LE(st.cpu.max_us, st.wall.max_us * 1.01 + 1.0) << "CPU time is read inside wall time";
  const tutorial::State got = rt.execute([](Graph& g) { return pendulumState(g); });
  EXPECT_LT((got - directPendulum(initial, s.tick, kPeriod)).cwiseAbs().maxCoeff(), kTolerance);
  const auto records = drainLog(rt);
  EXPECT_TRUE(logHas(records, LogLevel::Info, "loop started running at tick 0"));
  EXPECT_TRUE(logHas(records, LogLevel::Info, "loop stopped at tick"));
}

TEST(rt_runtime, OverrunSkipsToTheNextBoundaryWithoutBurst) {
  constexpr double kSlowPeriod = 2e-3;
  constexpr auto kPeriodNs = static_cast<std::int64_t>(kSlowPeriod * 1e9);
  constexpr std::int64_t kSlowNs = kPeriodNs * 5 / 2;
  const std::vector<Time> slowTicks = {10, 30, 31, 50};
  auto g = std::make_unique<Graph>("slow", kSlowPeriod);
  auto& ticker = addEntity<SlowTicker>(*g, "ticker", slowTicks, kSlowNs);
  g->scheduler.compile();
  Runtime rt(std::move(g));
  rt.execute([&](Graph&) { ticker.runtime = &rt; });
  rt.start();
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 70; }));
  rt.stop();
  const RuntimeStatus s = rt.status();
  const std::vector<TickRecord> records = rt.execute([&](Graph&) { return ticker.records; });
  ASSERT_EQ(records.size(), static_cast<std::size_t>(s.tick));
  std::vector<std::int64_t> boundaries;
  for (std::size_t k = 0; k < records.size(); ++k) {
    const TickRecord& r = records[k];
    ASSERT_EQ(r.t, static_cast<Time>(k)) << "one tick counter step per computed tick";
    EXPECT_GE(r.startNs, r.boundaryNs) << "tick " << k << " started before its boundary";
    EXPECT_EQ(r.boundaryNs - records[0].boundaryNs, (r.boundary - records[0].boundary) * kPeriodNs);
    if (k > 0) {
      EXPECT_GT(r.boundary, records[k - 1].boundary) << "two ticks in one period";
    }
    boundaries.push_back(r.boundary);
  }
  EXPECT_EQ(records[0].boundary, 0);
  for (Time k : slowTicks) {
    const TickRecord& slow = records[k];
    const TickRecord& next = records[k + 1];
    EXPECT_GE(slow.endNs - slow.startNs, kSlowNs);
    // The next tick waits for the first boundary after the slow one ended: no catch-up burst.
    EXPECT_GT(next.boundaryNs, slow.endNs) << "tick " << k + 1 << " ran in a burst";
    EXPECT_GE(next.boundary - slow.boundary, 3) << "2.5 periods of work skip at least 2";
  }
  // Every boundary gap above one is an overrun and its skipped periods, spurious ones included
  // (a loaded machine may preempt the loop), so the counts are exact.
  boundaries.push_back(s.boundary);
  std::uint64_t overruns = 0;
  std::uint64_t skipped = 0;
  for (std::size_t k = 1; k < boundaries.size(); ++k) {
    const std::int64_t gap = boundaries[k] - boundaries[k - 1];
    overruns += gap > 1 ? 1 : 0;
    skipped += static_cast<std::uint64_t>(gap - 1);
  }
  const rt::TickStatsSummary st = rt.stats();
  EXPECT_GE(st.overruns, slowTicks.size());
  EXPECT_EQ(st.overruns, overruns);
  EXPECT_EQ(st.skipped, skipped);
  EXPECT_GE(st.skipped, 2 * slowTicks.size());
  EXPECT_GE(st.wall.max_us, static_cast<double>(kSlowNs) / 1e3);
  EXPECT_TRUE(logHas(drainLog(rt), LogLevel::Warning, "overrun at tick"));
}

TEST(rt_runtime, PauseStepResume) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  rt.start(true);
  // Paused, the loop still serves boundaries and requests, and computes nothing.
  ASSERT_TRUE(waitUntil([&] { return rt.status().boundary >= 5; }));
  EXPECT_EQ(rt.status().state, RunState::Paused);
  EXPECT_EQ(rt.status().tick, 0);
  EXPECT_EQ(rt.execute([](Graph& g) { return pendulumState(g)(1); }), 0.1);
  EXPECT_EQ(rt.step(5), 5);
  EXPECT_EQ(rt.status().tick, 5);
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(rt.status().tick, 5);
  EXPECT_EQ(rt.step(1), 6);
  EXPECT_EQ(codeOf([&] { rt.step(0); }), ErrorCode::InvalidArgument);
  EXPECT_TRUE(rt.resume());
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 30; }));
  EXPECT_EQ(rt.status().state, RunState::Running);
  EXPECT_EQ(messageOf([&] { rt.step(1); }),
            "Runtime::step: the loop is not paused (state: running)");
  EXPECT_TRUE(rt.pause());
  const std::int64_t t = rt.status().tick;
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(rt.status().tick, t);
  EXPECT_EQ(rt.status().state, RunState::Paused);
  rt.stop();
  EXPECT_FALSE(rt.pause());
  EXPECT_EQ(rt.status().tick, t);
  const tutorial::State got = rt.execute([](Graph& g) { return pendulumState(g); });
  EXPECT_LT((got - directPendulum(initial, t, kPeriod)).cwiseAbs().maxCoeff(), kTolerance);
  const auto records = drainLog(rt);
  EXPECT_TRUE(logHas(records, LogLevel::Info, "running at tick 6"));
  EXPECT_TRUE(logHas(records, LogLevel::Info, "paused at tick"));
}

TEST(rt_runtime, MisuseIsRefused) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  rt.start();
  EXPECT_EQ(messageOf([&] { rt.start(); }), "Runtime::start: the loop already runs");
  EXPECT_EQ(messageOf([&] { rt.runBatch(1); }),
            "Runtime::runBatch: the loop thread runs; stop() it first");
  // From inside a request the loop thread cannot join or wait for itself.
  EXPECT_EQ(codeOf([&] { rt.execute([&](Graph&) { rt.stop(); }); }), ErrorCode::Busy);
  EXPECT_EQ(codeOf([&] { rt.execute([&](Graph&) { rt.step(1); }); }), ErrorCode::Busy);
  // A request posted from a request applies at once.
  EXPECT_EQ(rt.execute([&](Graph&) { return rt.execute([](Graph&) { return 7; }); }), 7);
  rt.stop();
  rt.stop();
  EXPECT_EQ(rt.status().state, RunState::Stopped);
}

TEST(rt_runtime, StopAppliesPendingRequests) {
  auto g = std::make_unique<Graph>("slow-period", 0.2);
  auto& probe = addEntity<Probe>(*g, "probe");
  g->scheduler.compile();
  Runtime rt(std::move(g));
  rt.start(true);
  ASSERT_TRUE(waitUntil([&] { return rt.status().boundary >= 1; }));
  struct Incr : Request {
    Probe* p = nullptr;
    void apply(Graph&) noexcept override { ++p->shared; }
  };
  std::vector<Incr> requests(20);
  for (Incr& r : requests) {
    r.p = &probe;
    ASSERT_TRUE(rt.post(r));
  }
  rt.stop();
  for (const Incr& r : requests) EXPECT_TRUE(r.done());
  EXPECT_EQ(rt.execute([&](Graph&) { return probe.shared; }), 20);
}

TEST(rt_runtime, StatusSnapshotsAreConsistent) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  rt.start();
  std::atomic<bool> stop{false};
  std::int64_t reads = 0;
  std::int64_t inconsistent = 0;
  std::int64_t backwards = 0;
  std::thread reader([&] {
    std::int64_t lastTick = 0;
    std::int64_t lastBoundary = 0;
    while (!stop.load()) {
      const RuntimeStatus s = rt.status();
      ++reads;
      if (s.time != static_cast<double>(s.tick) * kPeriod || s.period != kPeriod ||
          s.state != RunState::Running || s.faulted || !s.fault.empty()) {
        ++inconsistent;
      }
      if (s.tick < lastTick || s.boundary < lastBoundary) ++backwards;
      lastTick = s.tick;
      lastBoundary = s.boundary;
    }
  });
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 100; }));
  stop.store(true);
  reader.join();
  rt.stop();
  EXPECT_GT(reads, 0);
  EXPECT_EQ(inconsistent, 0);
  EXPECT_EQ(backwards, 0);
}

}  // namespace
}  // namespace sot::test
