// Entity lifecycle through the runtime: onStart and onStop around a loop thread, a batch and a
// replaced graph; runtime reset (refused while running); a throwing onStart latches a fault.
#include "runtime_fixtures.hpp"

namespace sot::test {
namespace {

/// Counts its lifecycle calls, in order, in a log shared with the test.
class Recorder : public Entity {
 public:
  Recorder(const std::string& name, std::vector<std::string>& log, bool throwOnStart = false)
      : Entity(name), log_(log), throwOnStart_(throwOnStart) {
    setPeriodic(true);
  }
  void onStart() override {
    log_.push_back(name() + ".start");
    if (throwOnStart_) throw Error(ErrorCode::NotFound, "no hardware");
  }
  void onStop() override { log_.push_back(name() + ".stop"); }
  void reset() override { log_.push_back(name() + ".reset"); }
  void tick(const TickContext&) override { ++ticks; }
  void safeTick(const TickContext&) noexcept override { ++safeTicks; }
  int ticks = 0;
  int safeTicks = 0;

 private:
  std::vector<std::string>& log_;
  bool throwOnStart_;
};

std::unique_ptr<Graph> recorderGraph(const std::string& name, std::vector<std::string>& log,
                                     bool throwOnStart = false) {
  auto g = std::make_unique<Graph>(name, 0.001);
  g->pool.add(std::make_unique<Recorder>(name + "_a", log, throwOnStart));
  g->pool.add(std::make_unique<Recorder>(name + "_b", log));
  g->scheduler.compile();
  return g;
}

TEST(rt_lifecycle, ABatchStartsAndStopsEveryEntityOnce) {
  std::vector<std::string> log;
  Runtime rt(recorderGraph("g", log));
  ASSERT_TRUE(rt.runBatch(3, [&](const Graph& g, std::int64_t) {
    EXPECT_EQ(log.size(), 2u) << "started before the first tick, not stopped yet";
    (void)g;
  }));
  EXPECT_EQ(log, (std::vector<std::string>{"g_a.start", "g_b.start", "g_a.stop", "g_b.stop"}));
  EXPECT_EQ(rt.execute([](Graph& g) { return static_cast<Recorder&>(g.pool.entity("g_a")).ticks; }),
            3);
}

TEST(rt_lifecycle, TheLoopThreadStartsStopsAndAReplacedGraphIsHandedOver) {
  std::vector<std::string> log;
  Runtime rt(recorderGraph("g", log));
  rt.start(true);
  ASSERT_TRUE(waitUntil([&] { return rt.status().state == RunState::Paused; }));
  EXPECT_EQ(rt.execute([&](Graph&) { return log; }),
            (std::vector<std::string>{"g_a.start", "g_b.start"}))
      << "started once the loop runs, paused or not";
  EXPECT_TRUE(rt.resume());
  EXPECT_TRUE(rt.pause());
  EXPECT_EQ(rt.execute([&](Graph&) { return log.size(); }), 2u) << "pausing is not stopping";
  auto old = rt.replaceGraph(recorderGraph("h", log));
  rt.stop();
  EXPECT_EQ(log, (std::vector<std::string>{"g_a.start", "g_b.start", "g_a.stop", "g_b.stop",
                                           "h_a.start", "h_b.start", "h_a.stop", "h_b.stop"}));
}

TEST(rt_lifecycle, ResetIsRefusedWhileRunningAndResetsEveryEntityOtherwise) {
  const tutorial::State initial = tilted(0.1);
  auto graph = makePendulumGraph(0.001, tutorial::State::Zero());
  // Configured (not set) to start tilted: what reset() goes back to.
  const tutorial::PendulumParameters defaults;
  Params params;
  params.set("cart_mass", defaults.cartMass);
  params.set("pendulum_mass", defaults.pendulumMass);
  params.set("length", defaults.length);
  params.set("state", Vector(initial));
  graph->pool.entity("IP").applyParams(params);
  Runtime rt(std::move(graph));
  ASSERT_TRUE(rt.runBatch(100));
  EXPECT_NE(pendulumState(*rt.execute([](Graph& g) { return &g; })), initial);
  rt.start();
  try {
    rt.reset();
    ADD_FAILURE() << "reset while running must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::Busy);
    EXPECT_NE(std::string(e.what()).find("pause it first"), std::string::npos) << e.what();
  }
  ASSERT_TRUE(rt.pause());
  const std::int64_t tick = rt.status().tick;
  rt.reset();
  EXPECT_EQ(rt.status().tick, tick) << "the tick counter goes on";
  EXPECT_EQ(rt.execute([](Graph& g) { return pendulumState(g); }), initial)
      << "the state the pendulum had after configuration";
  EXPECT_EQ(rt.step(100), tick + 100);
  rt.stop();
  // The same 100 ticks from the initial state as the batch above computed.
  EXPECT_LT(
      (rt.execute([](Graph& g) { return pendulumState(g); }) - directPendulum(initial, 100, 0.001))
          .cwiseAbs()
          .maxCoeff(),
      1e-12);
}

TEST(rt_lifecycle, AThrowingOnStartLatchesAFaultAndTheClockGoesOnWithSafeTicks) {
  std::vector<std::string> log;
  Runtime rt(recorderGraph("g", log, true));
  EXPECT_FALSE(rt.runBatch(4));
  const RuntimeStatus s = rt.status();
  EXPECT_TRUE(s.faulted);
  EXPECT_EQ(s.tick, 4);
  EXPECT_STREQ(s.fault.entity.data(), "g_a");
  EXPECT_EQ(s.fault.code, ErrorCode::NotFound);
  EXPECT_STREQ(faultText(s.fault).c_str(), "entity g_a: onStart: no hardware");
  const auto counts = rt.execute([](Graph& g) {
    auto& a = static_cast<Recorder&>(g.pool.entity("g_a"));
    auto& b = static_cast<Recorder&>(g.pool.entity("g_b"));
    return std::vector<int>{a.ticks, a.safeTicks, b.ticks, b.safeTicks};
  });
  EXPECT_EQ(counts, (std::vector<int>{0, 4, 0, 4}));
  EXPECT_TRUE(rt.execute([](Graph& g) { return g.pool.entity("g_a").faulted(); }));
}

}  // namespace
}  // namespace sot::test
