#include <gtest/gtest.h>

#include <sot/plugin.hpp>
#include <sot/pool.hpp>
#include <sot/scheduler.hpp>

#include "test_signals.hpp"

SOT_PLUGIN_DECLARE(tutorial);

namespace sot {
namespace {

/// The pendulum in closed loop plus a diamond fed by a clock, all as one graph.
struct Graph {
  Factory factory;
  Pool pool;
  Scheduler scheduler{pool};
  test::Clock* clock = nullptr;
  test::Sum* sum = nullptr;

  Graph() {
    registerPlugin(factory, "tutorial", &sot_plugin_register_tutorial);
    pool.create(factory, "InvertedPendulum", "IP");
    Entity& k = pool.create(factory, "FeedbackController", "K");
    pool.plug("IP.state", "K.state");
    pool.plug("K.force", "IP.force");
    k.call("setGain", {Value(Vector((Vector(4) << -1.6, -45.3, -3.3, -11.3).finished()))});
    pool.signal("IP.state").setValue(Value(Vector((Vector(4) << 0, 0.2, 0, 0).finished())));
    clock = static_cast<test::Clock*>(&pool.add(std::make_unique<test::Clock>("clock", 0.01)));
    auto& l = static_cast<test::Offset&>(pool.add(std::make_unique<test::Offset>("l", 1.0)));
    auto& r = static_cast<test::Offset&>(pool.add(std::make_unique<test::Offset>("r", -3.0)));
    sum = static_cast<test::Sum*>(&pool.add(std::make_unique<test::Sum>("sum")));
    l.x.plug(clock->value);
    r.x.plug(l.y);
    sum->a.plug(l.y);
    sum->b.plug(r.y);
    scheduler.addSignal(sum->sum);
    scheduler.compile();
  }

  /// Every tick: the pendulum state, the force and the diamond's output.
  std::vector<double> run(int ticks) {
    std::vector<double> trace;
    for (Time t = 0; t < ticks; ++t) {
      EXPECT_TRUE(scheduler.tick(t, 0.001)) << scheduler.fault();
      const Vector s = pool.signal("IP.state").peek().asVector();
      trace.insert(trace.end(), s.data(), s.data() + s.size());
      trace.push_back(pool.signal("K.force").peek().asDouble());
      trace.push_back(sum->sum.value());
    }
    return trace;
  }
};

class CachingSwitch : public ::testing::Test {
 protected:
  void TearDown() override { setCachingEnabled(true); }
};

TEST_F(CachingSwitch, ResultsAreIdenticalWithAndWithoutCaching) {
  constexpr int kTicks = 2000;
  Graph cached;
  std::vector<double> withCache = cached.run(kTicks);
  int cachedComputations = cached.sum->computations + cached.clock->computations;

  setCachingEnabled(false);
  Graph uncached;
  std::vector<double> withoutCache = uncached.run(kTicks);
  int uncachedComputations = uncached.sum->computations + uncached.clock->computations;

  ASSERT_EQ(withCache.size(), withoutCache.size());
  for (std::size_t i = 0; i < withCache.size(); ++i) {
    ASSERT_EQ(withCache[i], withoutCache[i]) << "entry " << i;  // bit for bit
  }
  // The switch really changes the evaluation: without caching the clock is computed once per
  // read (three readers per tick) instead of once per tick.
  EXPECT_EQ(cached.clock->computations, kTicks);
  EXPECT_GT(uncachedComputations, 2 * cachedComputations);
}

TEST_F(CachingSwitch, WithoutCachingEveryReadRecomputes) {
  setCachingEnabled(false);
  test::Offset e("e");
  e.x.setConstant(1.0);
  e.y(0);
  e.y(0);
  e.y(0);
  EXPECT_EQ(e.computations, 3);
  EXPECT_TRUE(e.y.isOutdated(0));
}

}  // namespace
}  // namespace sot
