#include <gtest/gtest.h>

#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>

#include "../../rt/alloc_counter.hpp"
#include "test_entities.hpp"

// The SOT's joint limits, closed around a robot that integrates its control, and the tick's
// allocations with inequalities active.

SOT_PLUGIN_DECLARE(solver);
SOT_PLUGIN_DECLARE(solvertest);

namespace sot::solver::test {
namespace {

constexpr double kHuge = 1.7976931348623157e308;

/// Four velocities: two free (a free flyer's +-largest double), two joints with limits. The
/// task asks 5 rad/s up on joint 2 and down on joint 3; a box above it keeps x0 + x1 within
/// [-0.5, 0.5] + swing. Long task names: strings built on the tick would allocate.
class SotLimits : public ::testing::Test {
 protected:
  SotLimits() {
    plugins_.addStatic("solver", &sot_plugin_register_solver);
    plugins_.addStatic("solvertest", &sot_plugin_register_solvertest);
  }

  std::unique_ptr<Graph> load() {
    return loader_.loadText(R"({"name": "l", "period": 0.01, "plugins": ["solver", "solvertest"],
      "entities": [
        {"name": "robot", "type": "TestRobot"},
        {"name": "velocity_box_inequality", "type": "TestBounds"},
        {"name": "push_every_joint_task", "type": "TestTask"},
        {"name": "sot", "type": "SOT", "params": {"dimension": 4, "period": 0.01,
                                                  "stack": ["velocity_box_inequality", "push_every_joint_task"]}}],
      "plugs": [{"from": "robot.state", "to": "sot.state"},
                {"from": "sot.control", "to": "robot.control"}],
      "set": {"robot.state": [0, 0, 0, 0],
              "sot.lowerJl": [-1.7976931348623157e308, -1.7976931348623157e308, -0.5, -1],
              "sot.upperJl": [1.7976931348623157e308, 1.7976931348623157e308, 0.3, 1],
              "sot.upperVl": [1.7976931348623157e308, 1.7976931348623157e308, 2, 0.5],
              "velocity_box_inequality.J": [[1, 1, 0, 0]], "velocity_box_inequality.lo": [-0.5], "velocity_box_inequality.hi": [0.5], "velocity_box_inequality.swing": 0.4,
              "push_every_joint_task.J": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
              "push_every_joint_task.b": [1, 2, 5, -5], "push_every_joint_task.swing": 0.5},
      "evaluate": ["sot.limitsActive", "sot.active", "sot.status"]})",
                            "l.json", "");
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_};
};

TEST_F(SotLimits, JointLimitsAreNeverViolated) {
  auto g = load();
  const Vector lower = Vector(Eigen::Vector4d(-kHuge, -kHuge, -0.5, -1));
  const Vector upper = Vector(Eigen::Vector4d(kHuge, kHuge, 0.3, 1));
  const Vector speed = Vector(Eigen::Vector4d(kHuge, kHuge, 2, 0.5));
  double boxExcess = 0.0;
  for (Time t = 0; t < 300; ++t) {
    ASSERT_TRUE(g->scheduler.tick(t, g->period)) << g->scheduler.fault();
    const Vector q = g->pool.signal("robot.state").peek().asVector();
    const Vector u = g->pool.signal("sot.control").peek().asVector();
    for (Eigen::Index j = 2; j < 4; ++j) {
      ASSERT_GE(q(j), lower(j) - 1e-12) << "tick " << t << " joint " << j;
      ASSERT_LE(q(j), upper(j) + 1e-12) << "tick " << t << " joint " << j;
      ASSERT_LE(std::abs(u(j)), speed(j) + 1e-12) << "tick " << t << " joint " << j;
    }
    const double s = 0.4 * std::sin(0.05 * static_cast<double>(t));
    boxExcess = std::max({boxExcess, u(0) + u(1) - (0.5 + s), (-0.5 + s) - u(0) - u(1)});
  }
  EXPECT_LE(boxExcess, 1e-12) << "the box is below the limits only, above the task";
  const Vector q = g->pool.signal("robot.state").peek().asVector();
  EXPECT_NEAR(q(2), 0.3, 1e-9) << "joint 2 reached its upper limit";
  EXPECT_NEAR(q(3), -1.0, 1e-9) << "joint 3 went down at its speed limit, then stopped";
  EXPECT_EQ(g->pool.signal("sot.limitsActive").peek().asInt(), 2);
  EXPECT_EQ(g->pool.signal("sot.status").peek().asInt() & 1, 1) << "push is not met";
}

TEST_F(SotLimits, TicksAllocateNothingOnceSizedEvenWithActiveInequalities) {
  if (!sot::test::mallocCounted()) GTEST_SKIP() << "malloc is owned by the sanitizer";
  auto g = load();
  for (Time t = 0; t < 5; ++t) ASSERT_TRUE(g->scheduler.tick(t, g->period));
  bool ok = true;
  std::int64_t limits = 0;
  const SignalBase& limitsActive = g->pool.signal("sot.limitsActive");  // no lookup inside
  sot::test::AllocWindow window;
  for (Time t = 5; t < 400; ++t) {
    ok = g->scheduler.tick(t, g->period) && ok;
    limits = std::max(limits, limitsActive.peek().asInt());
  }
  const sot::test::AllocCount d = window.delta();
  ASSERT_TRUE(ok) << g->scheduler.fault();
  EXPECT_EQ(d.total(), 0u) << d.news << " new, " << d.mallocs << " malloc";
  EXPECT_GE(limits, 1) << "a limit was active in the window";
  EXPECT_EQ(g->pool.signal("sot.active").peek().asVector().size(), 2);
}

}  // namespace
}  // namespace sot::solver::test
