#include <gtest/gtest.h>

#include <dynamic_entity.hpp>
#include <kinematics.hpp>
#include <filesystem>
#include <random>
#include <sot/deployment.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>

SOT_PLUGIN_DECLARE(dynamics);

namespace sot::dynamics {
namespace {

const std::filesystem::path kPanda =
    std::filesystem::path(SOT_ROBOTS_CORPUS) / "panda_description/panda.urdf";

class DynamicTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kPanda)) GTEST_SKIP() << "no robots corpus beside the project";
    plugins_.addStatic("dynamics", &sot_plugin_register_dynamics);
  }
  Factory factory_;
  PluginLoader plugins_{factory_};
};

TEST_F(DynamicTest, OutputsAreTheModelsAndComputeOnlyWhatIsRead) {
  Pool pool;
  Entity& e = pool.create(factory_, "Dynamic", "dyn");
  Params p;
  p.set("urdf", kPanda.string());
  p.set("floating_base", false);
  p.setStringMap("op_points", {{"hand", "panda_hand"}});
  e.applyParams(p);
  const RobotModel model = loadUrdfFile(kPanda.string());
  Eigen::VectorXd q(model.nv);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < model.nv; ++i) q(i) = u(rng);
  e.signal("position").setValue(Value(Vector(q)));
  KinematicsData kin(model);
  forwardKinematics(model, kin, q);
  EXPECT_LT((e.signal("com").read(1).asVector() - centerOfMass(model, kin)).norm(), 1e-12);
  // Only what com needs was computed.
  EXPECT_EQ(e.signal("inertia").time(), kNever);
  EXPECT_EQ(e.signal("Jhand").time(), kNever);
  Eigen::MatrixXd J(6, model.nv);
  frameJacobian(model, kin, *model.findFrame("panda_hand"), J);
  EXPECT_LT((e.signal("Jhand").read(1).asMatrix() - J).norm(), 1e-12);
  EXPECT_LT((e.signal("hand").read(1).asHomogeneous() -
             framePose(kin, *model.findFrame("panda_hand")).matrix())
                .norm(),
            1e-12);
  EXPECT_EQ(e.signal("kinematics").peek().asInt(), 1);  // forward kinematics ran once
  EXPECT_EQ(e.signal("upperJl").peek().asVector(), model.upperJl);
  EXPECT_EQ(e.call("getDimension", {}).asInt(), model.nv);
  EXPECT_EQ(e.call("getJointNames", {}).asList().size(), model.jointNames().size());
  e.call("createOpPoint", {Value("elbow"), Value("panda_link4")});
  EXPECT_NE(e.findSignal("Jelbow"), nullptr);
  EXPECT_THROW(e.call("createOpPoint", {Value("x"), Value("nowhere")}), Error);
}

TEST_F(DynamicTest, ADeploymentBuildsItWithItsOpPoints) {
  DeploymentLoader loader(factory_, plugins_);
  const std::string descriptor = R"({"name": "d", "plugins": ["dynamics"],
    "entities": [{"name": "dyn", "type": "Dynamic", "params": {
      "urdf": ")" + kPanda.string() +
                                 R"(", "op_points": {"hand": "panda_hand"}}}],
    "set": {"dyn.position": [0, 0, 0, -1, 0, 1, 0, 0, 0], "dyn.velocity": [0, 0, 0, 0, 0, 0, 0, 0, 0]},
    "evaluate": ["dyn.Jhand", "dyn.gravityTorque", "dyn.dynamicDrift"]})";
  auto g = loader.loadText(descriptor, "d.json", "");
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  EXPECT_EQ(g->pool.signal("dyn.Jhand").peek().asMatrix().cols(), 9);
  // At rest the drift is the gravity torque.
  EXPECT_LT((g->pool.signal("dyn.dynamicDrift").peek().asVector() -
             g->pool.signal("dyn.gravityTorque").peek().asVector())
                .norm(),
            1e-12);
}

}  // namespace
}  // namespace sot::dynamics
