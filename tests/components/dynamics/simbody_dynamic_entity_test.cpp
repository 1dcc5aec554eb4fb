#include <gtest/gtest.h>

#include <filesystem>
#include <robot_model.hpp>
#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/pool.hpp>

#include "test_models.hpp"

SOT_PLUGIN_DECLARE(dynamics);

// DynamicSimbody through the plugin: the same params, signals and commands as Dynamic, and the
// same values (to 1e-9 relative to each signal's size) on a floating-base humanoid.

namespace sot::dynamics {
namespace {

const std::filesystem::path kHumanoid =
    std::filesystem::path(SOT_ROBOTS_CORPUS) / "simple_humanoid_description/simple_humanoid.urdf";

Eigen::MatrixXd asMatrix(const Value& v) {
  switch (v.type()) {
    case ValueType::Vector:
      return v.asVector();
    case ValueType::Matrix:
      return v.asMatrix();
    case ValueType::Homogeneous:
      return v.asHomogeneous();
    case ValueType::Int:
      return Eigen::MatrixXd::Constant(1, 1, static_cast<double>(v.asInt()));
    default:
      ADD_FAILURE() << "unexpected value type";
      return {};
  }
}

class DynamicSimbodyTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kHumanoid)) GTEST_SKIP() << "no robots corpus beside the project";
    plugins_.addStatic("dynamics", &sot_plugin_register_dynamics);
  }

  Entity& make(Pool& pool, const std::string& type) {
    Entity& e = pool.create(factory_, type, type);
    Params p;
    p.set("urdf", kHumanoid.string());
    p.set("floating_base", true);
    p.setStringMap("op_points", {{"rh", "r_wrist"}, {"lf", "l_ankle"}});
    e.applyParams(p);
    e.call("createOpPoint", {Value("chest"), Value("torso")});
    return e;
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
};

TEST_F(DynamicSimbodyTest, GivesTheSameSignalsAndValuesAsDynamic) {
  Pool pool;
  Entity& native = make(pool, "Dynamic");
  Entity& simbody = make(pool, "DynamicSimbody");
  ModelOptions o;
  o.floatingBase = true;
  const RobotModel model = loadUrdfFile(kHumanoid.string(), o);
  unsigned seed = 4;
  for (Time t = 1; t <= 3; ++t) {
    Eigen::VectorXd q = robots::randomConfiguration(model, seed);
    q.segment<3>(3) *= 0.2;  // roughly upright: the ZMP exists
    const Eigen::VectorXd v = 0.3 * robots::randomVelocity(model, seed);
    const Eigen::VectorXd a = 0.3 * robots::randomVelocity(model, seed);
    for (Entity* e : {&native, &simbody}) {
      e->signal("position").setValue(Value(Vector(q)));
      e->signal("velocity").setValue(Value(Vector(v)));
      e->signal("acceleration").setValue(Value(Vector(a)));
    }
    ASSERT_EQ(native.signals().size(), simbody.signals().size());
    int compared = 0;
    for (SignalBase* s : native.signals()) {
      SignalBase* twin = simbody.findSignal(s->name());
      ASSERT_NE(twin, nullptr) << s->name();
      EXPECT_EQ(twin->direction(), s->direction()) << s->name();
      if (s->direction() != Direction::Out || s->name() == "kinematics") continue;
      const Eigen::MatrixXd expected = asMatrix(s->read(t));
      const Eigen::MatrixXd actual = asMatrix(twin->read(t));
      ASSERT_EQ(expected.rows(), actual.rows()) << s->name();
      ASSERT_EQ(expected.cols(), actual.cols()) << s->name();
      const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
      EXPECT_LT((expected - actual).cwiseAbs().maxCoeff(), 1e-9 * scale) << s->name();
      ++compared;
    }
    // 3 op-points x 3, com, Jcom, inertia, drift, gravity, momenta, Jmomenta, zmp, 4 limits.
    EXPECT_EQ(compared, 9 + 12);
  }
  for (const char* command : {"getJointNames", "getDimension", "displayModel"}) {
    EXPECT_EQ(native.call(command, {}), simbody.call(command, {})) << command;
  }
}

}  // namespace
}  // namespace sot::dynamics
