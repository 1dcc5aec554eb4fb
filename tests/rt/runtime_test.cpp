// The runtime without a loop thread: construction, requests run on the caller's thread, and
// batch runs checked against direct calls of the pendulum model and against each other.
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

std::string printed(const tutorial::State& s) {
  char buf[128];
  std::snprintf(buf, sizeof(buf), "%.17g %.17g %.17g %.17g\n", s(0), s(1), s(2), s(3));
  return buf;
}

/// The pendulum state after every tick of a batch run, printed to the last bit.
std::string batchTrace(Runtime& rt, std::int64_t ticks) {
  std::string trace;
  EXPECT_TRUE(rt.runBatch(
      ticks, [&trace](const Graph& g, std::int64_t) { trace += printed(pendulumState(g)); }));
  return trace;
}

// ---------------------------------------------------------------------------------------------
// Construction and direct requests.

TEST(rt_runtime, RefusesBadGraphsAndOptions) {
  EXPECT_EQ(messageOf([] { Runtime rt(nullptr); }), "Runtime: expected a graph, got null");
  EXPECT_EQ(codeOf([] { Runtime rt(std::make_unique<Graph>("g", 0.0)); }),
            ErrorCode::InvalidArgument);
  EXPECT_EQ(messageOf([] { Runtime rt(std::make_unique<Graph>("g", -1e-3)); }),
            "Runtime: graph 'g': expected a period in (0, 3600] seconds, got -0.001000");
  RuntimeOptions bad;
  bad.queueCapacity = 0;
  EXPECT_EQ(messageOf([&] { Runtime rt(std::make_unique<Graph>("g", kPeriod), bad); }),
            "Runtime options: queueCapacity: expected 1 to 2^20, got 0");
  Runtime rt(std::make_unique<Graph>("g", kPeriod));
  EXPECT_EQ(codeOf([&] { rt.replaceGraph(nullptr); }), ErrorCode::InvalidArgument);
  const RuntimeStatus s = rt.status();
  EXPECT_EQ(s.state, RunState::Stopped);
  EXPECT_EQ(s.tick, 0);
  EXPECT_EQ(s.period, kPeriod);
  EXPECT_FALSE(s.faulted);
  EXPECT_STREQ(faultText(s.fault).c_str(), "");
  EXPECT_STREQ(runStateName(RunState::Paused), "paused");
}

TEST(rt_runtime, StoppedRuntimeRunsRequestsOnTheCallersThread) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const auto caller = std::this_thread::get_id();
  EXPECT_EQ(rt.execute([&](Graph& g) {
    return std::this_thread::get_id() == caller && g.name == "pendulum";
  }),
            true);
  Graph& ref = rt.execute([](Graph& g) -> Graph& { return g; });
  EXPECT_EQ(ref.name, "pendulum");
  int calls = 0;
  rt.execute([&calls](Graph&) { ++calls; });
  EXPECT_EQ(calls, 1);
  // What the function throws comes back with its code.
  EXPECT_EQ(codeOf([&] { rt.execute([](Graph& g) { return g.pool.entity("nobody").name(); }); }),
            ErrorCode::NotFound);
  NoopRequest noop;
  EXPECT_TRUE(rt.post(noop));
  EXPECT_TRUE(noop.done());
  EXPECT_EQ(rt.stats().requests, 5u);
  // Nothing to pause or step without a loop thread.
  EXPECT_FALSE(rt.pause());
  EXPECT_FALSE(rt.resume());
  EXPECT_EQ(messageOf([&] { rt.step(1); }),
            "Runtime::step: the loop is not paused (state: stopped)");
  EXPECT_TRUE(rt.clearFault());
}

// ---------------------------------------------------------------------------------------------
// Batch mode.

TEST(rt_runtime, BatchPendulumMatchesDirectModelCalls) {
  constexpr std::int64_t kTicks = 3000;
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  std::vector<tutorial::State> states;
  std::vector<std::int64_t> ticks;
  ASSERT_TRUE(rt.runBatch(kTicks, [&](const Graph& g, std::int64_t t) {
    states.push_back(pendulumState(g));
    ticks.push_back(t);
  }));
  ASSERT_EQ(states.size(), static_cast<std::size_t>(kTicks));
  tutorial::State expected = initial;
  for (std::int64_t t = 0; t < kTicks; ++t) {
    ASSERT_EQ(ticks[t], t);
    expected = directPendulum(expected, 1, kPeriod);
    ASSERT_LT((states[t] - expected).cwiseAbs().maxCoeff(), kTolerance) << "tick " << t;
  }
  EXPECT_LT(std::abs(expected(1)), 0.05) << "the controller balances the pole";
  const RuntimeStatus s = rt.status();
  EXPECT_EQ(s.state, RunState::Stopped);
  EXPECT_EQ(s.tick, kTicks);
  EXPECT_EQ(s.time, static_cast<double>(kTicks) * kPeriod);
  const rt::TickStatsSummary st = rt.stats();
  EXPECT_EQ(st.ticks, static_cast<std::uint64_t>(kTicks));
  EXPECT_EQ(st.wall.count, static_cast<std::uint64_t>(kTicks)) << "BatchTiming::Wall by default";
  EXPECT_EQ(st.cpu.count, 0u);
  EXPECT_EQ(st.overruns, 0u);
}

TEST(rt_runtime, BatchRunsAreBitIdenticalAndSplitFree) {
  constexpr std::int64_t kTicks = 2000;
  const tutorial::State initial(0.05, -0.2, 0.1, 0.3);
  Runtime a(makePendulumGraph(kPeriod, initial));
  Runtime b(makePendulumGraph(kPeriod, initial));
  RuntimeOptions cpuTimed;
  cpuTimed.batchTiming = BatchTiming::WallAndCpu;
  Runtime c(makePendulumGraph(kPeriod, initial), cpuTimed);
  const std::string first = batchTrace(a, kTicks);
  const std::string second = batchTrace(b, kTicks);
  // Split in two batches, with a request in between: the same bits.
  std::string split = batchTrace(c, 700);
  c.execute([](Graph&) {});
  split += batchTrace(c, kTicks - 700);
  EXPECT_EQ(std::count(first.begin(), first.end(), '\n'), kTicks);
  EXPECT_EQ(first, second);
  EXPECT_EQ(first, split);
  EXPECT_EQ(c.stats().cpu.count, static_cast<std::uint64_t>(kTicks));
  const tutorial::State last = a.execute([](Graph& g) { return pendulumState(g); });
  EXPECT_LT((last - directPendulum(initial, kTicks, kPeriod)).cwiseAbs().maxCoeff(), kTolerance);
}

TEST(rt_runtime, ARequestThatChangesTheGraphRecompilesTheSchedule) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  ASSERT_TRUE(rt.runBatch(10));
  // What a command that plugs does (Task.add, SOT.push): the schedule goes stale.
  rt.execute([](Graph& g) { g.pool.plug("K.force", "IP.force"); });
  ASSERT_TRUE(rt.runBatch(10)) << faultText(rt.status().fault).c_str();
  EXPECT_FALSE(rt.status().faulted);
  EXPECT_EQ(rt.status().tick, 20);
}

TEST(rt_runtime, BatchAppliesRequestsBetweenTicks) {
  constexpr std::int64_t kHold = 100;
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  // Another thread posts while the batch runs; afterTick holds the batch until it has posted,
  // so the request must be applied before the next tick.
  struct ReadTick : Request {
    Time seen = kNever;
    void apply(Graph& g) noexcept override { seen = g.pool.entity("IP").signal("state").time(); }
  } request;
  std::atomic<bool> posted{false};
  std::thread poster([&] {
    waitUntil([&] { return rt.status().state == RunState::Running; });
    posted.store(rt.post(request));
    waitUntil([&] { return request.done(); });
  });
  ASSERT_TRUE(rt.runBatch(2 * kHold, [&](const Graph&, std::int64_t t) {
    if (t == kHold) waitUntil([&] { return posted.load(); });
  }));
  poster.join();
  ASSERT_TRUE(posted.load());
  ASSERT_TRUE(request.done());
  EXPECT_LE(request.seen, kHold) << "applied before the tick after the hold";
  // From afterTick (the thread that runs the graph) requests apply at once, between two ticks.
  std::vector<double> forces;
  ASSERT_TRUE(rt.runBatch(3, [&](const Graph& g, std::int64_t) {
    forces.push_back(
        rt.execute([](Graph& h) { return h.pool.entity("K").signal("force").peek().asDouble(); }));
    EXPECT_EQ(&g, &rt.execute([](Graph& h) -> Graph& { return h; }));
  }));
  EXPECT_EQ(forces.size(), 3u);
  EXPECT_EQ(codeOf([&] { rt.runBatch(1, [&](const Graph&, std::int64_t) { rt.runBatch(1); }); }),
            ErrorCode::Busy);
  EXPECT_EQ(codeOf([&] { rt.runBatch(-1); }), ErrorCode::InvalidArgument);
  EXPECT_EQ(rt.status().state, RunState::Stopped) << "a throwing afterTick ends the batch";
  EXPECT_EQ(rt.status().tick, 2 * kHold + 4);
  EXPECT_TRUE(rt.runBatch(0));
}

TEST(rt_runtime, AFaultIsLatchedWhileTheBatchsClockGoesOn) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  ASSERT_TRUE(rt.runBatch(50));
  const tutorial::State held = rt.execute([](Graph& g) { return pendulumState(g); });
  rt.execute([](Graph& g) { g.pool.entity("K").signal("gain").setValue(Value(Vector::Ones(3))); });
  int after = 0;
  EXPECT_FALSE(rt.runBatch(50, [&after](const Graph&, std::int64_t) { ++after; }));
  EXPECT_EQ(after, 50) << "every tick is computed: safe actions";
  EXPECT_EQ(rt.status().tick, 100);
  EXPECT_EQ(rt.stats().ticks, 100u);
  EXPECT_TRUE(rt.status().faulted);
  EXPECT_EQ(rt.status().fault.tick, 50);
  EXPECT_STREQ(rt.status().fault.entity.data(), "K");
  EXPECT_EQ(rt.execute([](Graph& g) { return pendulumState(g); }), held) << "nothing moved";
  EXPECT_FALSE(rt.runBatch(1)) << "latched";
  rt.execute([](Graph& g) {
    g.pool.entity("K").signal("gain").setValue(Value(Vector(pendulumGain().transpose())));
  });
  ASSERT_TRUE(rt.clearFault());
  ASSERT_TRUE(rt.runBatch(50));
  EXPECT_EQ(rt.status().tick, 151);
  // The pendulum integrated 50 ticks before the fault and 50 after it: 100 in all.
  EXPECT_LT((rt.execute([](Graph& g) { return pendulumState(g); }) -
             directPendulum(initial, 100, kPeriod))
                .cwiseAbs()
                .maxCoeff(),
            kTolerance);
  // A request that changes the topology is followed by a recompile; one that leaves a graph
  // that does not compile (a scheduled signal reading an unplugged input) faults at the next
  // tick.
  rt.execute([](Graph& g) { g.pool.create(tutorialFactory(), "FeedbackController", "K2"); });
  EXPECT_TRUE(rt.runBatch(1)) << faultText(rt.status().fault).c_str();
  rt.execute([](Graph& g) {
    g.scheduler.addSignal(
        g.pool.create(tutorialFactory(), "FeedbackController", "K3").signal("force"));
  });
  EXPECT_FALSE(rt.runBatch(1));
  EXPECT_STREQ(faultText(rt.status().fault).c_str(), "the graph changed since compile()");
  rt.execute([](Graph& g) {
    g.pool.remove("K3");
    g.scheduler.compile();
  });
  ASSERT_TRUE(rt.clearFault());
  EXPECT_TRUE(rt.runBatch(1));
}

}  // namespace
}  // namespace sot::test
