#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <engine.hpp>
#include <filesystem>
#include <iostream>
#include <map>
#include <simbody_engine.hpp>
#include <sot/error.hpp>

#include "simbody_physical_copy.hpp"
#include "test_models.hpp"

// The Simbody twin against the native engine, on every test robot with a fixed and a floating
// base, at seeded random configurations within the joint limits and random v, a and tau. The
// two share only the URDF (Simbody keeps fixed joints as welds where the native engine merges
// bodies) and the conventions, so agreement checks the merge, the algorithms and the mapping.
// Simbody refuses TALOS's and Romeo's non-physical inertias: those two run on a copy of their
// URDF with physical ones (simbody_physical_copy.hpp), in both engines.
//
// Errors are the largest entry of |native - simbody| divided by max(1, largest entry of
// |native|): absolute for quantities of order one (poses in metres, the CoM), relative to the
// quantity's own size for the others (Jacobians, M, torques, momenta reach hundreds).

namespace sot::dynamics {
namespace robots {
// Test names and failure messages show the robot, not its bytes.
void PrintTo(const TestRobot& robot, std::ostream* out) { *out << robot.label; }
}  // namespace robots

namespace {

using robots::TestRobot;

constexpr double kTolerance = 1e-9;

double error(const Eigen::MatrixXd& native, const Eigen::MatrixXd& simbody) {
  return (native - simbody).cwiseAbs().maxCoeff() / std::max(1.0, native.cwiseAbs().maxCoeff());
}

/// The worst error seen per quantity over the whole suite, printed at its end.
std::map<std::string, double>& worst() {
  static std::map<std::string, double> w;
  return w;
}

class SimbodyTwin : public ::testing::TestWithParam<TestRobot> {
 public:
  static void TearDownTestSuite() {
    for (const auto& [quantity, e] : worst()) {
      std::cout << "[ simbody ] max error " << quantity << ": " << e << "\n";
    }
  }

 protected:
  void SetUp() override {
    TestRobot robot = GetParam();
    const std::string tag = "sot_simbody_" + robot.label + "_" + std::to_string(::getpid());
    const robots::PhysicalCopy copy =
        robots::physicalCopy(robot.path, std::filesystem::temp_directory_path().string(), tag);
    if (!copy.links.empty()) {
      // The published file loads with a warning per link at fault, and Simbody takes it with
      // those inertias made physical; the comparison runs on the independent physical copy.
      const RobotModel published = robots::loadTestRobot(robot);
      for (const auto& link : copy.links) {
        EXPECT_TRUE(robots::anyContains(published.warnings, "link \"" + link + "\": ")) << link;
      }
      EXPECT_NO_THROW(makeSimbodyEngine(std::make_shared<const RobotModel>(published), robot.path));
      robot.path = copy_ = copy.path;
    }
    // Simbody's bodies carry the physical inertias (massless moving links get the regularising
    // mass): the native engine runs on the same physical robot.
    model_ = std::make_shared<const RobotModel>(physicalModel(robots::loadTestRobot(robot)));
    native_ = makeNativeEngine(model_);
    simbody_ = makeSimbodyEngine(model_, robot.path);
  }

  void TearDown() override {
    if (!copy_.empty()) std::filesystem::remove(copy_);
  }

  /// Records and checks one comparison.
  void agree(const std::string& quantity, const Eigen::MatrixXd& native,
             const Eigen::MatrixXd& simbody, const std::string& where = "") {
    ASSERT_EQ(native.rows(), simbody.rows()) << quantity;
    ASSERT_EQ(native.cols(), simbody.cols()) << quantity;
    const double e = error(native, simbody);
    double& w = worst()[quantity];
    w = std::max(w, e);
    EXPECT_LT(e, kTolerance) << quantity << " " << where << "\nnative:\n"
                             << native << "\nsimbody:\n"
                             << simbody;
  }

  std::string copy_;  ///< a physical copy of the URDF, when Simbody refuses the original
  std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<Engine> native_;
  std::unique_ptr<Engine> simbody_;
};

TEST_P(SimbodyTwin, KinematicsAgree) {
  const RobotModel& m = *model_;
  unsigned seed = 31;
  Eigen::MatrixXd Jn(6, m.nv), Js(6, m.nv), Cn(3, m.nv), Cs(3, m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = robots::randomConfiguration(m, seed);
    native_->setPosition(q);
    simbody_->setPosition(q);
    for (const Frame& f : m.frames) {
      agree("frame pose", native_->framePose(f).matrix(), simbody_->framePose(f).matrix(), f.name);
      for (const JacobianFrame r : {JacobianFrame::Local, JacobianFrame::WorldAligned}) {
        native_->frameJacobian(f, r, Jn);
        simbody_->frameJacobian(f, r, Js);
        agree(r == JacobianFrame::Local ? "local Jacobian" : "world Jacobian", Jn, Js, f.name);
      }
    }
    agree("CoM", native_->centerOfMass(), simbody_->centerOfMass());
    native_->comJacobian(Cn);
    simbody_->comJacobian(Cs);
    agree("Jcom", Cn, Cs);
  }
}

TEST_P(SimbodyTwin, DynamicsAgree) {
  const RobotModel& m = *model_;
  unsigned seed = 47;
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(m.nv);
  Eigen::MatrixXd Mn(m.nv, m.nv), Ms(m.nv, m.nv), An(6, m.nv), As(6, m.nv);
  Eigen::VectorXd tn(m.nv), ts(m.nv), an(m.nv), as(m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = robots::randomConfiguration(m, seed);
    const Eigen::VectorXd v = robots::randomVelocity(m, seed);
    const Eigen::VectorXd a = robots::randomVelocity(m, seed);
    const Eigen::VectorXd tau = robots::randomVelocity(m, seed);
    native_->setPosition(q);
    simbody_->setPosition(q);
    native_->massMatrix(Mn);
    simbody_->massMatrix(Ms);
    agree("mass matrix", Mn, Ms);
    native_->inverseDynamics(v, a, tn);
    simbody_->inverseDynamics(v, a, ts);
    agree("inverse dynamics", tn, ts);
    native_->inverseDynamics(zero, zero, tn);
    simbody_->inverseDynamics(zero, zero, ts);
    agree("gravity torque", tn, ts);
    // Random torques on Romeo's regularised 1e-6 kg finger links give accelerations of 1e10:
    // a is compared relative to its size, and so is the torque the Simbody a needs natively.
    native_->forwardDynamics(v, tau, an);
    simbody_->forwardDynamics(v, tau, as);
    agree("forward dynamics", an, as);
    native_->inverseDynamics(v, as, tn);
    agree("forward dynamics (torque)", tau, tn);
    agree("centroidal momentum", native_->centroidalMomentum(v), simbody_->centroidalMomentum(v));
    native_->centroidalMatrix(An);
    simbody_->centroidalMatrix(As);
    agree("centroidal matrix", An, As);
  }
}

TEST_P(SimbodyTwin, ANonFiniteConfigurationIsRefused) {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(model_->nv);
  q(q.size() - 1) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(simbody_->setPosition(q), Error);
  q(q.size() - 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(simbody_->setPosition(q), Error);
  EXPECT_THROW(simbody_->setPosition(Eigen::VectorXd::Zero(model_->nv + 1)), Error);
}

INSTANTIATE_TEST_SUITE_P(Robots, SimbodyTwin, ::testing::ValuesIn(robots::allRobots()),
                         [](const auto& info) { return robots::robotLabel(info.param); });
// Without the corpus and without shipped robots there is nothing to compare.
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(SimbodyTwin);

}  // namespace
}  // namespace sot::dynamics
