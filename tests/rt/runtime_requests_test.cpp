// Requests to a running loop: the full queue, application between ticks, races with start and
// stop, graph replacement and the fault latch.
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
// Requests.

TEST(rt_runtime, FullQueueRejectsWithoutBlockingTheLoop) {
  RuntimeOptions options;
  options.queueCapacity = 4;
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)), options);
  rt.start();
  // Block the loop inside a request, then fill the queue behind it.
  GateRequest gate;
  ASSERT_TRUE(rt.post(gate));
  ASSERT_TRUE(waitUntil([&] { return gate.entered.load(); }));
  std::vector<NoopRequest> queued(4);
  for (NoopRequest& r : queued) EXPECT_TRUE(rt.post(r));
  NoopRequest refused;
  EXPECT_FALSE(rt.post(refused));
  EXPECT_EQ(messageOf([&] { rt.execute([](Graph&) {}); }),
            "Runtime::execute: request queue full (4 requests pending); the loop is behind or "
            "blocked, retry");
  EXPECT_EQ(rt.stats().rejected, 2u);
  gate.open.store(true);
  ASSERT_TRUE(waitUntil([&] { return queued.back().done(); }));
  EXPECT_FALSE(refused.done());
  // A burst of posts, faster than the loop drains 4 per period, while it keeps ticking.
  const std::int64_t before = rt.status().tick;
  std::vector<NoopRequest> burst(2000);
  std::uint64_t rejected = 0;
  std::vector<NoopRequest*> accepted;
  for (NoopRequest& r : burst) {
    if (rt.post(r)) {
      accepted.push_back(&r);
    } else {
      ++rejected;
    }
  }
  EXPECT_GT(rejected, 0u);
  ASSERT_TRUE(waitUntil([&] {
    for (NoopRequest* r : accepted) {
      if (!r->done()) return false;
    }
    return true;
  }));
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick > before + 20; }));
  rt.stop();
  const rt::TickStatsSummary st = rt.stats();
  EXPECT_EQ(st.rejected, 2u + rejected);
  EXPECT_EQ(st.requests, 1u + 4u + accepted.size());
}

TEST(rt_runtime, RequestsAreAppliedBetweenTicksNeverDuringOne) {
  constexpr int kPosters = 2;
  constexpr int kPerPoster = 300;
  auto g = std::make_unique<Graph>("probe", kPeriod);
  // Each tick busy for 200 us: a request applied mid-tick would very likely be caught.
  auto& probe = addEntity<Probe>(*g, "probe", 200'000);
  g->scheduler.compile();
  Runtime rt(std::move(g));
  rt.start();
  std::atomic<int> midTick{0};
  std::vector<std::thread> posters;
  for (int p = 0; p < kPosters; ++p) {
    posters.emplace_back([&] {
      for (int i = 0; i < kPerPoster; ++i) {
        rt.execute([&](Graph&) {
          if (probe.inTick) midTick.fetch_add(1);
          ++probe.shared;
        });
      }
    });
  }
  for (auto& t : posters) t.join();
  rt.stop();
  EXPECT_EQ(midTick.load(), 0);
  const auto [shared, torn, ticks] = rt.execute([&](Graph&) {
    return std::tuple<std::int64_t, std::int64_t, std::int64_t>(probe.shared, probe.torn,
                                                                probe.ticks);
  });
  EXPECT_EQ(shared, kPosters * kPerPoster);
  EXPECT_EQ(torn, 0);
  EXPECT_EQ(ticks, rt.status().tick);
  EXPECT_GT(ticks, 0);
}

TEST(rt_runtime, DirectRequestsRaceSafelyWithStartAndStop) {
  constexpr int kPosters = 2;
  constexpr int kPerPoster = 400;
  auto g = std::make_unique<Graph>("probe", kPeriod);
  auto& probe = addEntity<Probe>(*g, "probe");
  g->scheduler.compile();
  Runtime rt(std::move(g));
  std::atomic<bool> done{false};
  std::thread toggler([&] {
    while (!done.load()) {
      rt.start(true);
      std::this_thread::sleep_for(2ms);
      rt.stop();
    }
  });
  std::vector<std::thread> posters;
  for (int p = 0; p < kPosters; ++p) {
    posters.emplace_back([&] {
      for (int i = 0; i < kPerPoster; ++i) rt.execute([&](Graph&) { ++probe.shared; });
    });
  }
  for (auto& t : posters) t.join();
  done.store(true);
  toggler.join();
  EXPECT_EQ(rt.execute([&](Graph&) { return probe.shared; }), kPosters * kPerPoster);
  EXPECT_EQ(rt.stats().requests, static_cast<std::uint64_t>(kPosters * kPerPoster + 1));
}

// ---------------------------------------------------------------------------------------------
// Replacing the graph, faults.

TEST(rt_runtime, ReplaceGraphWhileRunning) {
  const tutorial::State initial = tilted(0.1);
  std::unique_ptr<Graph> a = makePendulumGraph(kPeriod, initial, "a");
  const Graph* aPtr = a.get();
  auto b = std::make_unique<Graph>("b", kPeriod);
  auto& probe = addEntity<Probe>(*b, "probe");
  b->scheduler.compile();
  Runtime rt(std::move(a));
  rt.start();
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 50; }));
  std::unique_ptr<Graph> old = rt.replaceGraph(std::move(b));
  ASSERT_EQ(old.get(), aPtr);
  ASSERT_TRUE(waitUntil([&] { return rt.execute([&](Graph&) { return probe.ticks; }) >= 20; }));
  rt.stop();
  const auto [first, last, ticks] = rt.execute([&](Graph& g) {
    EXPECT_EQ(g.name, "b");
    return std::tuple<Time, Time, std::int64_t>(probe.first, probe.last, probe.ticks);
  });
  // The counter carries on: b's first tick is the one after a's last, none lost or repeated.
  const Time aLast = old->pool.entity("IP").signal("state").time();
  EXPECT_EQ(first, aLast + 1);
  EXPECT_EQ(last, rt.status().tick - 1);
  EXPECT_EQ(ticks, rt.status().tick - first);
  EXPECT_LT(
      (pendulumState(*old) - directPendulum(initial, aLast + 1, kPeriod)).cwiseAbs().maxCoeff(),
      kTolerance);
  EXPECT_TRUE(logHas(drainLog(rt), LogLevel::Info, "graph 'b' replaces 'a' at tick"));
}

TEST(rt_runtime, AFaultLatchesTheClockGoesOnAndClearFaultRecovers) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  rt.start();
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 20; }));
  rt.execute([](Graph& g) { g.pool.entity("K").signal("gain").setValue(Value(Vector::Ones(3))); });
  ASSERT_TRUE(waitUntil([&] { return rt.status().faulted; }));
  const RuntimeStatus faulted = rt.status();
  EXPECT_STREQ(faultText(faulted.fault).c_str(),
               "signal K.gain: size 3, expected 4 (the size of state)");
  const tutorial::State held = rt.execute([](Graph& g) { return pendulumState(g); });
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= faulted.tick + 10; }))
      << "the clock goes on";
  EXPECT_GE(rt.stats().ticks, static_cast<std::uint64_t>(faulted.tick + 10));
  EXPECT_EQ(rt.execute([](Graph& g) { return pendulumState(g); }), held) << "held meanwhile";
  const auto records = drainLog(rt);
  EXPECT_TRUE(logHas(records, LogLevel::Error,
                     "safe actions until clearFault() (the clock goes on): signal K.gain: size 3"));
  // Requests are still served: restore the gain, then clear.
  rt.execute([](Graph& g) {
    g.pool.entity("K").signal("gain").setValue(Value(Vector(pendulumGain().transpose())));
  });
  EXPECT_TRUE(rt.clearFault());
  const std::int64_t cleared = rt.status().tick;
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= cleared + 20; }));
  rt.stop();
  const RuntimeStatus s = rt.status();
  EXPECT_FALSE(s.faulted);
  EXPECT_TRUE(s.fault.empty());
  EXPECT_EQ(s.faults, 1u);
  EXPECT_NE(rt.execute([](Graph& g) { return pendulumState(g); }), held) << "it moves again";
  EXPECT_TRUE(logHas(drainLog(rt), LogLevel::Info, "fault cleared at tick"));
}

}  // namespace
}  // namespace sot::test
