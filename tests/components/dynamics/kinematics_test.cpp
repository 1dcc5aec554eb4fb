#include <gtest/gtest.h>

#include <dynamics_reference.hpp>
#include <filesystem>
#include <kinematics.hpp>
#include <optional>
#include <random>
#include <rigid_body_dynamics.hpp>

#include "../../rt/alloc_counter.hpp"
#include "test_models.hpp"

namespace sot::dynamics {
namespace {

using robots::allRobots;
using robots::integrate;
using robots::loadTestRobot;
using robots::randomConfiguration;
using robots::randomVelocity;
using robots::robotLabel;
using robots::rotationVector;
using robots::TestRobot;

/// q moved by h along the k-th velocity direction.
Eigen::VectorXd along(const RobotModel& m, const Eigen::VectorXd& q, int k, double h) {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(m.nv);
  v(k) = h;
  return integrate(m, q, v);
}

/// Central differences of a frame's pose, expressed in the frame, along each velocity direction.
Eigen::MatrixXd numericJacobian(const RobotModel& m, const Eigen::VectorXd& q, const Frame& f) {
  constexpr double h = 1e-6;
  KinematicsData d(m);
  forwardKinematics(m, d, q);
  const Eigen::Isometry3d pose = framePose(d, f);
  Eigen::MatrixXd J(6, m.nv);
  for (int k = 0; k < m.nv; ++k) {
    Eigen::Isometry3d t[2];
    for (int s = 0; s < 2; ++s) {
      forwardKinematics(m, d, along(m, q, k, s == 0 ? h : -h));
      t[s] = framePose(d, f);
    }
    J.block<3, 1>(0, k) =
        pose.linear().transpose() * (t[0].translation() - t[1].translation()) / (2 * h);
    J.block<3, 1>(3, k) = (rotationVector(pose.linear().transpose() * t[0].linear()) -
                           rotationVector(pose.linear().transpose() * t[1].linear())) /
                          (2 * h);
  }
  return J;
}

Eigen::MatrixXd numericComJacobian(const RobotModel& m, const Eigen::VectorXd& q) {
  constexpr double h = 1e-6;
  KinematicsData d(m);
  Eigen::MatrixXd J(3, m.nv);
  for (int k = 0; k < m.nv; ++k) {
    Eigen::Vector3d c[2];
    for (int s = 0; s < 2; ++s) {
      forwardKinematics(m, d, along(m, q, k, s == 0 ? h : -h));
      c[s] = centerOfMass(m, d);
    }
    J.col(k) = (c[0] - c[1]) / (2 * h);
  }
  return J;
}

TEST(Kinematics, ATwoLinkArmMatchesItsClosedForm) {
  const std::string arm = R"(<robot name="arm">
    <link name="base"/>
    <link name="l1"><inertial><mass value="1"/><origin xyz="0 0 0.5"/>
      <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="l2"><inertial><mass value="1"/><origin xyz="0 0 0.5"/>
      <inertia ixx="0.1" iyy="0.1" izz="0.1" ixy="0" ixz="0" iyz="0"/></inertial></link>
    <link name="tip"/>
    <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 1"/>
      <axis xyz="0 1 0"/><limit lower="-3" upper="3" velocity="1" effort="1"/></joint>
    <joint name="t" type="fixed"><parent link="l2"/><child link="tip"/><origin xyz="0 0 1"/></joint>
  </robot>)";
  const RobotModel m = parseUrdf(arm, "arm.urdf");
  KinematicsData d(m);
  const double q1 = 0.3;
  const double q2 = -0.7;
  forwardKinematics(m, d, Eigen::Vector2d(q1, q2));
  // Rotations about y tilt z towards x: tip = (sin q1 + sin(q1+q2), 0, cos q1 + cos(q1+q2)).
  const Eigen::Vector3d tip(std::sin(q1) + std::sin(q1 + q2), 0, std::cos(q1) + std::cos(q1 + q2));
  EXPECT_LT((framePose(d, *m.findFrame("tip")).translation() - tip).norm(), 1e-14);
  const Eigen::Vector3d com = 0.5 * (0.5 * Eigen::Vector3d(std::sin(q1), 0, std::cos(q1)) +
                                     Eigen::Vector3d(std::sin(q1) + 0.5 * std::sin(q1 + q2), 0,
                                                     std::cos(q1) + 0.5 * std::cos(q1 + q2)));
  EXPECT_LT((centerOfMass(m, d) - com).norm(), 1e-14);
}

class CorpusKinematics : public ::testing::TestWithParam<TestRobot> {};

TEST_P(CorpusKinematics, JacobiansMatchFiniteDifferencesAndAllocateNothing) {
  const RobotModel m = loadTestRobot(GetParam());
  unsigned seed = 42;
  KinematicsData d(m);
  Eigen::MatrixXd J(6, m.nv);
  Eigen::MatrixXd Jcom(3, m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, seed);
    for (const Frame& f : m.frames) {
      if (f.body == 0 && !m.floatingBase) continue;
      forwardKinematics(m, d, q);
      frameJacobian(m, d, f, J);
      ASSERT_LT((J - numericJacobian(m, q, f)).cwiseAbs().maxCoeff(), 1e-6) << f.name;
    }
    forwardKinematics(m, d, q);
    comJacobian(m, d, Jcom);
    EXPECT_LT((Jcom - numericComJacobian(m, q)).cwiseAbs().maxCoeff(), 1e-6);
  }
  const Eigen::VectorXd q = randomConfiguration(m, seed);
  test::AllocWindow window;
  forwardKinematics(m, d, q);
  for (const Frame& f : m.frames) frameJacobian(m, d, f, J);
  comJacobian(m, d, Jcom);
  const Eigen::Vector3d c = centerOfMass(m, d);
  EXPECT_EQ(window.delta().total(), 0u);
  EXPECT_TRUE(c.allFinite());
}

/// Kinetic energy from the bodies' motion, found by differencing their poses along v.
double kineticEnergyFromMotion(const RobotModel& m, const Eigen::VectorXd& q,
                               const Eigen::VectorXd& v) {
  constexpr double h = 1e-6;
  KinematicsData plus(m);
  KinematicsData minus(m);
  forwardKinematics(m, plus, integrate(m, q, h * v));
  forwardKinematics(m, minus, integrate(m, q, -h * v));
  double e = 0;
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    const Inertia& in = m.bodies[i].inertia;
    const Eigen::Vector3d vc = (plus.bodyPose[i] * in.com - minus.bodyPose[i] * in.com) / (2 * h);
    const Eigen::Vector3d w =
        rotationVector(plus.bodyPose[i].linear() * minus.bodyPose[i].linear().transpose()) /
        (2 * h);
    const Eigen::Matrix3d r = plus.bodyPose[i].linear();
    e += 0.5 * in.mass * vc.squaredNorm() + 0.5 * w.dot(r * in.rotational * r.transpose() * w);
  }
  return e;
}

double potentialEnergy(const RobotModel& m, const Eigen::VectorXd& q) {
  KinematicsData d(m);
  forwardKinematics(m, d, q);
  return 9.81 * m.movingMass * centerOfMass(m, d).z();
}

TEST_P(CorpusKinematics, ReferenceDynamicsMatchEnergies) {
  // The physical robot: as published, Romeo's massless fingers leave M singular.
  const RobotModel m = physicalModel(loadTestRobot(GetParam()));
  unsigned seed = 7;
  KinematicsData d(m);
  ReferenceData ref(m);
  Eigen::MatrixXd M(m.nv, m.nv);
  Eigen::VectorXd g(m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, seed);
    const Eigen::VectorXd v = randomVelocity(m, seed);
    forwardKinematics(m, d, q);
    massMatrixReference(m, d, ref, M);
    EXPECT_LT((M - M.transpose()).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_EQ(Eigen::LLT<Eigen::MatrixXd>(M).info(), Eigen::Success) << "not positive definite";
    const double energy = 0.5 * v.dot(M * v);
    EXPECT_NEAR(energy, kineticEnergyFromMotion(m, q, v), 1e-6 * std::max(1.0, energy));
    gravityTorqueReference(m, d, ref, g);
    for (int k = 0; k < m.nv; ++k) {
      constexpr double h = 1e-6;
      const double dv =
          (potentialEnergy(m, along(m, q, k, h)) - potentialEnergy(m, along(m, q, k, -h))) /
          (2 * h);
      ASSERT_NEAR(g(k), dv, 1e-5 * std::max(1.0, std::abs(dv))) << "coordinate " << k;
    }
  }
}

TEST_P(CorpusKinematics, RecursiveDynamicsAgreeWithTheReferenceAndAllocateNothing) {
  const RobotModel m = loadTestRobot(GetParam());
  unsigned seed = 11;
  DynamicsData d(m);
  ReferenceData ref(m);
  Eigen::MatrixXd M(m.nv, m.nv), Mref(m.nv, m.nv), Mp(m.nv, m.nv), Mm(m.nv, m.nv);
  Eigen::VectorXd tau(m.nv), bias(m.nv), gref(m.nv), zero = Eigen::VectorXd::Zero(m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, seed);
    const Eigen::VectorXd v = randomVelocity(m, seed);
    const Eigen::VectorXd acc = randomVelocity(m, seed);
    updateTransforms(m, d, q);
    massMatrixReference(m, d.kin, ref, Mref);
    gravityTorqueReference(m, d.kin, ref, gref);
    crba(m, d, M);
    const double scale = std::max(1.0, Mref.cwiseAbs().maxCoeff());
    EXPECT_LT((M - Mref).cwiseAbs().maxCoeff(), 1e-10 * scale);
    rnea(m, d, zero, zero, bias);
    EXPECT_LT((bias - gref).cwiseAbs().maxCoeff(),
              1e-9 * std::max(1.0, gref.cwiseAbs().maxCoeff()));
    rnea(m, d, zero, acc, tau);
    EXPECT_LT((tau - bias - Mref * acc).cwiseAbs().maxCoeff(),
              1e-9 * scale * std::max(1.0, acc.norm()));
    // The velocity terms: v . C(q, v) v = v . dM/dt v / 2, with dM/dt by central differences.
    rnea(m, d, v, zero, tau);
    constexpr double h = 1e-6;
    updateTransforms(m, d, integrate(m, q, h * v));
    crba(m, d, Mp);
    updateTransforms(m, d, integrate(m, q, -h * v));
    crba(m, d, Mm);
    const double power = v.dot(tau - bias);
    const double half = 0.5 * v.dot((Mp - Mm) / (2 * h) * v);
    EXPECT_NEAR(power, half, 1e-5 * std::max(1.0, std::abs(half)));
  }
  const Eigen::VectorXd q = randomConfiguration(m, seed);
  Eigen::VectorXd v = Eigen::VectorXd::Ones(m.nv);
  Eigen::VectorXd acc(m.nv);
  test::AllocWindow window;
  updateTransforms(m, d, q);
  crba(m, d, M);
  rnea(m, d, v, zero, tau);
  aba(m, d, v, tau, acc);
  EXPECT_EQ(window.delta().total(), 0u);
}

TEST_P(CorpusKinematics, ForwardDynamicsInvertsInverseDynamics) {
  // Forward dynamics simulates the physical robot (Romeo's massless fingers get a mass): so
  // must inverse dynamics, for one to invert the other.
  const RobotModel m = physicalModel(loadTestRobot(GetParam()));
  unsigned seed = 13;
  DynamicsData d(m);
  Eigen::VectorXd tau(m.nv), back(m.nv);
  for (int trial = 0; trial < 3; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(m, seed);
    const Eigen::VectorXd v = randomVelocity(m, seed);
    const Eigen::VectorXd acc = randomVelocity(m, seed);
    updateTransforms(m, d, q);
    rnea(m, d, v, acc, tau);
    aba(m, d, v, tau, back);
    // Light links (1e-6 kg regularised bodies) make M badly conditioned: relative to its size.
    EXPECT_LT((back - acc).cwiseAbs().maxCoeff(), 1e-6 * std::max(1.0, acc.cwiseAbs().maxCoeff()));
  }
}

INSTANTIATE_TEST_SUITE_P(Robots, CorpusKinematics, ::testing::ValuesIn(allRobots()),
                         [](const auto& info) { return robotLabel(info.param); });
GTEST_ALLOW_UNINSTANTIATED_PARAMETERIZED_TEST(CorpusKinematics);

/// A double pendulum hanging from a heavy base welded to the world: two point masses m1, m2 at
/// the ends of links of lengths l1, l2, turning about y.
RobotModel twoPointMasses(double m1, double m2, double l1, double l2) {
  auto mass = [](const char* name, double m, double x) {
    return std::string("<link name=\"") + name + "\"><inertial><origin xyz=\"" + std::to_string(x) +
           " 0 0\"/><mass value=\"" + std::to_string(m) +
           "\"/><inertia ixx=\"0\" iyy=\"0\" izz=\"0\" ixy=\"0\" ixz=\"0\" iyz=\"0\"/>"
           "</inertial></link>";
  };
  auto joint = [](const char* name, const char* parent, const char* child, double x) {
    return std::string("<joint name=\"") + name + "\" type=\"continuous\"><parent link=\"" +
           parent + "\"/><child link=\"" + child + "\"/><origin xyz=\"" + std::to_string(x) +
           " 0 0\"/><axis xyz=\"0 1 0\"/></joint>";
  };
  const std::string xml = "<robot name=\"p\">" + mass("base", 50.0, 0.3) + mass("a", m1, l1) +
                          mass("b", m2, l2) + joint("ja", "base", "a", 0.0) +
                          joint("jb", "a", "b", l1) + "</robot>";
  return parseUrdf(xml, "pendulum.urdf");
}

TEST(CenterOfMass, AFixedBaseCountsTheMovingBodiesOnlyAsPinocchioDoes) {
  const double m1 = 1.5, m2 = 0.5, l1 = 0.4, l2 = 0.3;
  const RobotModel m = twoPointMasses(m1, m2, l1, l2);
  KinematicsData d(m);
  Eigen::MatrixXd J(3, 2);
  for (const auto& [a, b] : {std::pair{0.0, 0.0}, {0.7, -1.2}, {-2.0, 0.4}}) {
    forwardKinematics(m, d, Eigen::Vector2d(a, b));
    // Turning by a about y takes (x, 0, 0) to (x cos a, 0, -x sin a).
    const Eigen::Vector3d p1(l1 * std::cos(a), 0, -l1 * std::sin(a));
    const Eigen::Vector3d p2 = p1 + Eigen::Vector3d(l2 * std::cos(a + b), 0, -l2 * std::sin(a + b));
    const Eigen::Vector3d expected = (m1 * p1 + m2 * p2) / (m1 + m2);
    EXPECT_LT((centerOfMass(m, d) - expected).norm(), 1e-12);
    const Eigen::Vector3d dp1(-l1 * std::sin(a), 0, -l1 * std::cos(a));
    const Eigen::Vector3d dp2b(-l2 * std::sin(a + b), 0, -l2 * std::cos(a + b));
    Eigen::MatrixXd expectedJ(3, 2);
    expectedJ.col(0) = (m1 * dp1 + m2 * (dp1 + dp2b)) / (m1 + m2);
    expectedJ.col(1) = m2 * dp2b / (m1 + m2);
    comJacobian(m, d, J);
    EXPECT_LT((J - expectedJ).norm(), 1e-12);
  }
  EXPECT_DOUBLE_EQ(m.movingMass, m1 + m2);
  EXPECT_DOUBLE_EQ(m.totalMass, 50.0 + m1 + m2);
}

}  // namespace
}  // namespace sot::dynamics
