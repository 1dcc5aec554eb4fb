#include <gtest/gtest.h>

#include <dynamic_entity.hpp>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <kinematics.hpp>
#include <memory>
#include <random>
#include <sot/deployment.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>

#include "test_models.hpp"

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

TEST_F(DynamicTest, PublishedRobotsLoadWithWarningsInDescribeAndAreRefusedWhenStrict) {
  const std::filesystem::path romeo =
      std::filesystem::path(SOT_ROBOTS_CORPUS) / "romeo_description/romeo.urdf";
  Pool pool;
  Params p;
  p.set("urdf", romeo.string());
  p.set("floating_base", true);
  Entity& e = pool.create(factory_, "Dynamic", "romeo");
  e.applyParams(p);
  const EntityInfo info = e.describe();
  EXPECT_TRUE(robots::anyContains(
      info.warnings, "link \"RElbowYawLink\": inertia breaks the triangle inequality"));
  EXPECT_TRUE(robots::anyContains(info.warnings, "have no mass and no inertia"));
  p.set("strict", true);
  Entity& s = pool.create(factory_, "Dynamic", "strict");
  try {
    s.applyParams(p);
    FAIL() << "a strict Dynamic accepted Romeo";
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("RElbowYawLink"), std::string::npos) << err.what();
  }
}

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
  // getUrdf hands viewers the text the model came from, byte for byte.
  std::ifstream urdf(kPanda, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(urdf)), std::istreambuf_iterator<char>());
  EXPECT_EQ(e.call("getUrdf", {}).asString(), text);
  e.call("createOpPoint", {Value("elbow"), Value("panda_link4")});
  EXPECT_NE(e.findSignal("Jelbow"), nullptr);
  EXPECT_THROW(e.call("createOpPoint", {Value("x"), Value("nowhere")}), Error);

  // What viewers find through the metadata: the same model, its q, its poses and CoM.
  const Metadata& m = e.metadata();
  ASSERT_TRUE(m.hasRole("robot_model"));
  const Command& urdfCommand = e.commands().at(m.property("urdf_command"));
  EXPECT_TRUE(urdfCommand.readOnly());
  EXPECT_EQ(e.call(urdfCommand.name(), {}).asString(), text);
  const std::string names = m.property("joint_names_command");
  EXPECT_TRUE(e.commands().at(names).readOnly());
  EXPECT_EQ(e.call(names, {}).asList().size(), static_cast<std::size_t>(model.nv));
  EXPECT_TRUE(e.signal("position").metadata().hasRole("configuration"));
  EXPECT_TRUE(e.signal("com").metadata().hasRole("com"));
  for (const char* op : {"hand", "elbow"}) {
    EXPECT_TRUE(e.signal(op).metadata().hasRole("pose")) << op;
    EXPECT_FALSE(e.signal(std::string("J") + op).metadata().hasRole("pose")) << op;
  }
  EXPECT_EQ(e.signal("elbow").metadata().property("frame"), "panda_link4");
  EXPECT_FALSE(e.commands().at("createOpPoint").readOnly()) << "it adds signals";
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

/// The ZMP from the rate of change of the centroidal momentum (central differences along the
/// motion): the ground wrench is f = dh/dt + m g z, moment dL/dt about the CoM.
Eigen::Vector3d zmpFromMomentumRate(const std::shared_ptr<const RobotModel>& m,
                                    const Eigen::VectorXd& q, const Eigen::VectorXd& v,
                                    const Eigen::VectorXd& a) {
  constexpr double h = 1e-6;
  const auto engine = makeNativeEngine(m);
  Vector6d momentum[2];
  for (int s = 0; s < 2; ++s) {
    const double dt = s == 0 ? h : -h;
    engine->setPosition(robots::integrate(*m, q, dt * v));
    momentum[s] = engine->centroidalMomentum(v + dt * a);
  }
  const Vector6d rate = (momentum[0] - momentum[1]) / (2 * h);
  engine->setPosition(q);
  const Eigen::Vector3d c = engine->centerOfMass();
  const Eigen::Vector3d f = rate.head<3>() + Eigen::Vector3d(0, 0, 9.81 * m->totalMass);
  const Eigen::Vector3d n = rate.tail<3>() + c.cross(f);
  return {-n.y() / f.z(), n.x() / f.z(), 0.0};
}

TEST_F(DynamicTest, TheZmpIsWhereTheMomentumRateSaysAndTheCoMAtRest) {
  const std::filesystem::path file =
      std::filesystem::path(SOT_ROBOTS_CORPUS) / "simple_humanoid_description/simple_humanoid.urdf";
  Pool pool;
  Entity& e = pool.create(factory_, "Dynamic", "dyn");
  Params p;
  p.set("urdf", file.string());
  p.set("floating_base", true);
  e.applyParams(p);
  ModelOptions o;
  o.floatingBase = true;
  const auto model = std::make_shared<const RobotModel>(loadUrdfFile(file.string(), o));
  unsigned seed = 21;
  Eigen::VectorXd q = robots::randomConfiguration(*model, seed);
  q.segment<3>(3) *= 0.2;  // roughly upright, so the ground pushes up
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model->nv);
  e.signal("position").setValue(Value(Vector(q)));
  e.signal("velocity").setValue(Value(Vector(zero)));
  e.signal("acceleration").setValue(Value(Vector(zero)));
  const Vector com = e.signal("com").read(1).asVector();
  const Vector still = e.signal("zmp").read(1).asVector();
  EXPECT_LT((still.head<2>() - com.head<2>()).norm(), 1e-12);
  EXPECT_EQ(still.z(), 0.0);
  const Eigen::VectorXd v = 0.3 * robots::randomVelocity(*model, seed);
  const Eigen::VectorXd a = 0.3 * robots::randomVelocity(*model, seed);
  e.signal("velocity").setValue(Value(Vector(v)));
  e.signal("acceleration").setValue(Value(Vector(a)));
  const Vector moving = e.signal("zmp").read(2).asVector();
  EXPECT_GT((moving - still).norm(), 1e-3);  // the motion moves it
  EXPECT_LT((moving - zmpFromMomentumRate(model, q, v, a)).norm(), 1e-6);
}

TEST_F(DynamicTest, AFixedBaseHasNoZmp) {
  Pool pool;
  Entity& e = pool.create(factory_, "Dynamic", "dyn");
  Params p;
  p.set("urdf", kPanda.string());
  p.set("floating_base", false);
  e.applyParams(p);
  const Vector zero = Vector::Zero(9);
  for (const char* s : {"position", "velocity", "acceleration"}) {
    e.signal(s).setValue(Value(zero));
  }
  EXPECT_THROW(e.signal("zmp").read(1), Error);
}

}  // namespace
}  // namespace sot::dynamics
