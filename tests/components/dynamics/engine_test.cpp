#include <gtest/gtest.h>

#include <engine.hpp>
#include <kinematics.hpp>

#include "../../rt/alloc_counter.hpp"
#include "test_models.hpp"

// The native engine's world-aligned Jacobians and centroidal quantities against independent
// computations: finite differences of poses, and the momentum summed body by body.

namespace sot::dynamics {
namespace {

using robots::TestRobot;

/// Central differences of a frame's origin and orientation in world axes along each velocity
/// direction.
Eigen::MatrixXd numericWorldJacobian(const RobotModel& m, const Eigen::VectorXd& q,
                                     const Frame& f) {
  constexpr double h = 1e-6;
  KinematicsData d(m);
  forwardKinematics(m, d, q);
  const Eigen::Matrix3d r = framePose(d, f).linear();
  Eigen::MatrixXd J(6, m.nv);
  for (int k = 0; k < m.nv; ++k) {
    Eigen::Isometry3d t[2];
    for (int s = 0; s < 2; ++s) {
      Eigen::VectorXd dv = Eigen::VectorXd::Zero(m.nv);
      dv(k) = s == 0 ? h : -h;
      forwardKinematics(m, d, robots::integrate(m, q, dv));
      t[s] = framePose(d, f);
    }
    J.block<3, 1>(0, k) = (t[0].translation() - t[1].translation()) / (2 * h);
    J.block<3, 1>(3, k) = (robots::rotationVector(t[0].linear() * r.transpose()) -
                           robots::rotationVector(t[1].linear() * r.transpose())) /
                          (2 * h);
  }
  return J;
}

/// Linear momentum and angular momentum about the CoM, body by body from each body's
/// Jacobian at its centre of mass.
Vector6d momentumByBodies(const RobotModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  KinematicsData d(m);
  forwardKinematics(m, d, q);
  const Eigen::Vector3d c = centerOfMass(m, d);
  Eigen::MatrixXd J(6, m.nv);
  Vector6d h = Vector6d::Zero();
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const Inertia& in = m.bodies[i].inertia;
    bodyComJacobian(m, d, i, J);
    const Eigen::Vector3d vc = J.topRows<3>() * v;
    const Eigen::Vector3d w = J.bottomRows<3>() * v;
    const Eigen::Matrix3d r = d.bodyPose[i].linear();
    h.head<3>() += in.mass * vc;
    h.tail<3>() +=
        r * in.rotational * r.transpose() * w + in.mass * (d.bodyPose[i] * in.com - c).cross(vc);
  }
  return h;
}

class EngineTest : public ::testing::TestWithParam<TestRobot> {};

TEST_P(EngineTest, WorldAlignedJacobiansMatchFiniteDifferences) {
  const auto model = std::make_shared<const RobotModel>(robots::loadTestRobot(GetParam()));
  const RobotModel& m = *model;
  const auto engine = makeNativeEngine(model);
  unsigned seed = 5;
  Eigen::MatrixXd J(6, m.nv);
  for (int trial = 0; trial < 2; ++trial) {
    const Eigen::VectorXd q = robots::randomConfiguration(m, seed);
    engine->setPosition(q);
    for (const Frame& f : m.frames) {
      engine->frameJacobian(f, JacobianFrame::WorldAligned, J);
      ASSERT_LT((J - numericWorldJacobian(m, q, f)).cwiseAbs().maxCoeff(), 1e-6) << f.name;
    }
  }
}

TEST_P(EngineTest, CentroidalMomentumMatchesTheSumOverBodies) {
  const auto model = std::make_shared<const RobotModel>(robots::loadTestRobot(GetParam()));
  const RobotModel& m = *model;
  const auto engine = makeNativeEngine(model);
  unsigned seed = 9;
  Eigen::MatrixXd A(6, m.nv), Jcom(3, m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = robots::randomConfiguration(m, seed);
    const Eigen::VectorXd v = robots::randomVelocity(m, seed);
    engine->setPosition(q);
    const Vector6d h = engine->centroidalMomentum(v);
    const Vector6d expected = momentumByBodies(m, q, v);
    const double scale = std::max(1.0, expected.cwiseAbs().maxCoeff());
    EXPECT_LT((h - expected).cwiseAbs().maxCoeff(), 1e-10 * scale);
    engine->centroidalMatrix(A);
    EXPECT_LT((A * v - expected).cwiseAbs().maxCoeff(), 1e-10 * scale);
    engine->comJacobian(Jcom);
    EXPECT_LT((A.topRows<3>() - m.movingMass * Jcom).cwiseAbs().maxCoeff(),
              1e-10 * std::max(1.0, m.movingMass));
  }
}

TEST_P(EngineTest, EveryQueryAllocatesNothing) {
  const auto model = std::make_shared<const RobotModel>(robots::loadTestRobot(GetParam()));
  const RobotModel& m = *model;
  const auto engine = makeNativeEngine(model);
  unsigned seed = 2;
  const Eigen::VectorXd q = robots::randomConfiguration(m, seed);
  const Eigen::VectorXd v = robots::randomVelocity(m, seed);
  Eigen::MatrixXd J(6, m.nv), Jcom(3, m.nv), M(m.nv, m.nv), A(6, m.nv);
  Eigen::VectorXd tau(m.nv), acc(m.nv);
  test::AllocWindow window;
  engine->setPosition(q);
  for (const Frame& f : m.frames) {
    J(0, 0) += engine->framePose(f).translation().x();
    engine->frameJacobian(f, JacobianFrame::Local, J);
    engine->frameJacobian(f, JacobianFrame::WorldAligned, J);
  }
  const Eigen::Vector3d c = engine->centerOfMass();
  engine->comJacobian(Jcom);
  engine->massMatrix(M);
  engine->inverseDynamics(v, v, tau);
  engine->forwardDynamics(v, tau, acc);
  const Vector6d h = engine->centroidalMomentum(v);
  engine->centroidalMatrix(A);
  EXPECT_EQ(window.delta().total(), 0u);
  EXPECT_TRUE(c.allFinite() && h.allFinite() && acc.allFinite());
}

INSTANTIATE_TEST_SUITE_P(Robots, EngineTest, ::testing::ValuesIn(robots::allRobots()),
                         [](const auto& info) { return robots::robotLabel(info.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(EngineTest);

}  // namespace
}  // namespace sot::dynamics
