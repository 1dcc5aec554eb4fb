// A Device in a deployment run by the Runtime in batch mode; the fault as the runtime reports
// it; no heap allocation per tick.
#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>

#include "../../rt/alloc_counter.hpp"
#include "device_fixture.hpp"

namespace sot::test {
namespace {

const char* const kDescriptor = R"({
  "name": "device", "period": 0.002, "plugins": ["device"],
  "entities": [
    {"name": "robot", "type": "Device",
     "params": {"floating_base": true, "state": [0, 0, 1, 0, 0, 0, 0.5, -0.5]}}],
  "set": {"robot.control": [0.2, 0, 0, 0, 0, 0, 1.0, -2.0],
          "robot.upperJl": [1e308, 1e308, 1e308, 1e308, 1e308, 1e308, 1.0, 1.0],
          "robot.lowerJl": [-1e308, -1e308, -1e308, -1e308, -1e308, -1e308, -1.0, -1.0]}
})";

class DeviceRuntimeTest : public ::testing::Test {
 protected:
  DeviceRuntimeTest() { plugins_.addStatic("device", &sot_plugin_register_device); }

  std::unique_ptr<Graph> load(const std::string& text) {
    return loader_.loadText(text, "device.json", "/tmp");
  }
  static Vector stateOf(const Graph& g) { return g.pool.signal("robot.state").peek().asVector(); }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_, DeploymentOptions{"/tmp"}};
};

TEST_F(DeviceRuntimeTest, BatchTicksIntegrateAConstantControl) {
  RuntimeOptions options;
  options.batchTiming = BatchTiming::None;
  Runtime rt(load(kDescriptor), options);
  std::vector<double> x;
  ASSERT_TRUE(rt.runBatch(300, [&](const Graph& g, std::int64_t) { x.push_back(stateOf(g)[0]); }));
  const Vector q = rt.execute([](Graph& g) { return stateOf(g); });
  for (std::size_t k = 0; k < x.size(); ++k) {
    ASSERT_NEAR(x[k], 0.2 * 0.002 * static_cast<double>(k + 1), 1e-15) << k;
  }
  EXPECT_NEAR(q[2], 1.0, 1e-15);
  EXPECT_NEAR(q[6], 1.0, 1e-15) << "0.5 + 300 * 0.002 * 1.0 = 1.1, bounded at 1";
  EXPECT_NEAR(q[7], -1.0, 1e-15);
  EXPECT_EQ(rt.status().tick, 300);
}

TEST_F(DeviceRuntimeTest, ANonFiniteControlFaultsTheRuntimeWhoseClockGoesOnUntilCleared) {
  Runtime rt(load(kDescriptor));
  ASSERT_TRUE(rt.runBatch(5));
  const Vector before = rt.execute([](Graph& g) { return stateOf(g); });
  rt.execute([](Graph& g) {
    Vector u = g.pool.signal("robot.control").peek().asVector();
    u[6] = std::numeric_limits<double>::infinity();
    static_cast<Input<Vector>&>(g.pool.signal("robot.control")).setConstant(u);
  });
  EXPECT_FALSE(rt.runBatch(3));
  const RuntimeStatus s = rt.status();
  EXPECT_TRUE(s.faulted);
  EXPECT_EQ(s.tick, 8) << "the clock goes on";
  EXPECT_EQ(s.fault.tick, 5);
  EXPECT_STREQ(s.fault.entity.data(), "robot");
  EXPECT_STREQ(s.fault.signal.data(), "control");
  EXPECT_STREQ(faultText(s.fault).c_str(),
               "signal robot.control: control[6] = inf is not finite; the robot holds its state "
               "until the fault is cleared");
  EXPECT_EQ(rt.execute([](Graph& g) { return stateOf(g); }), before);
  EXPECT_EQ(rt.execute([](Graph& g) { return g.pool.signal("robot.velocity").peek().asVector(); }),
            Vector(Vector::Zero(8)));
  EXPECT_TRUE(rt.execute([](Graph& g) { return g.pool.entity("robot").faulted(); }));
  rt.execute(
      [](Graph& g) { g.pool.signal("robot.control").setValue(Value(Vector(Vector::Zero(8)))); });
  EXPECT_FALSE(rt.runBatch(2)) << "latched: repaired, but not cleared";
  EXPECT_EQ(rt.execute([](Graph& g) { return stateOf(g); }), before);
  ASSERT_TRUE(rt.clearFault());
  EXPECT_FALSE(rt.execute([](Graph& g) { return g.pool.entity("robot").faulted(); }));
  ASSERT_TRUE(rt.runBatch(2));
  EXPECT_EQ(rt.status().tick, 12);
}

TEST_F(DeviceRuntimeTest, AnExportResumesWhereTheRobotIs) {
  auto g = load(kDescriptor);
  for (Time t = 0; t < 50; ++t) ASSERT_TRUE(g->scheduler.tick(t, g->period));
  auto again = load(exportDescriptor(*g, factory_));
  EXPECT_EQ(stateOf(*again), stateOf(*g));
  ASSERT_TRUE(g->scheduler.tick(50, g->period));
  ASSERT_TRUE(again->scheduler.tick(50, again->period));
  EXPECT_EQ(stateOf(*again), stateOf(*g));
}

TEST_F(DeviceRuntimeTest, ARobotFileGivesTheDimensionTheBaseAndThePosture) {
  // The descriptor skeleton of docs/deployment.md: {"type": "Device", "params": {"robot":
  // "robots/NAME/robot.json"}}.
  DeploymentLoader fromSource(factory_, plugins_, DeploymentOptions{SOT_TEST_SOURCE_DIR});
  std::string zeros = "0";
  for (int i = 1; i < 36; ++i) zeros += ", 0";
  auto g = fromSource.loadText(
      R"({"name": "h", "plugins": ["device"], "entities": [{"name": "robot", "type": "Device",
          "params": {"robot": "robots/adult_humanoid/robot.json"}}],
          "set": {"robot.control": [)" +
          zeros + "]}}",
      "h.json", "/tmp");
  Entity& robot = g->pool.entity("robot");
  EXPECT_EQ(robot.call("getDimension", {}).asInt(), 36);
  EXPECT_TRUE(robot.currentParams().getBool("floating_base"));
  EXPECT_NEAR(stateOf(*g)[2], 0.7887, 1e-4) << "the half-sitting posture's base height";
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  EXPECT_FALSE(robot.currentParams().has("robot")) << "an export writes the facts out";
}

TEST_F(DeviceTest, TicksAllocateNothing) {
  // Floating base, joints bounded, acceleration mode: every branch of the tick.
  Params p = params(12, true);
  p.set("control_type", std::string("acceleration"));
  device(p);
  Vector u = Vector::Constant(12, 0.5), lower = Vector::Constant(12, -1.0),
         upper = Vector::Constant(12, 1.0), vmax = Vector::Constant(12, 0.7);
  u.segment<3>(3) << 0.3, -0.2, 0.9;
  pool_.signal("robot.control").setValue(Value(u));
  pool_.signal("robot.lowerJl").setValue(Value(lower));
  pool_.signal("robot.upperJl").setValue(Value(upper));
  pool_.signal("robot.upperVl").setValue(Value(vmax));
  scheduler_.compile();
  ASSERT_TRUE(run(0, 3, 1e-3)) << fault_;
  const AllocWindow window;
  const bool ok = run(3, 3003, 1e-3);
  const AllocCount calls = window.delta();
  ASSERT_TRUE(ok) << fault_;
  EXPECT_EQ(calls.total(), 0u);
  EXPECT_EQ(state()[6], 1.0) << "the joints reached their velocity, then position bounds";
  EXPECT_EQ(velocity()[6], 0.0);
}

}  // namespace
}  // namespace sot::test
