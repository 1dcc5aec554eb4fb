// The robotics library's SO(3) and SE(3): roll-pitch-yaw both ways, also at and near pitch =
// +-pi/2, the exponentials against the 4x4 matrix exponential, the logarithms as their inverses,
// and the free flyer's integration and difference.
#include <gtest/gtest.h>

#include <random>
#include <robotics/joint_model.hpp>
#include <robotics/lie.hpp>

#include "lie_reference.hpp"

namespace sot::test {
namespace {

using robotics::rotationToRpy;
using robotics::rpyToRotation;

constexpr double kPi = 3.14159265358979323846;

TEST(FreeFlyer, RotationIsRzRyRx) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (int i = 0; i < 50; ++i) {
    const double r = angle(rng), p = angle(rng), y = angle(rng);
    EXPECT_LT((rpyToRotation(r, p, y) - rotationFromRpy(r, p, y)).norm(), 1e-15);
  }
}

TEST(FreeFlyer, RollPitchYawRoundTrip) {
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> angle(-kPi, kPi), pitch(-kPi / 2 + 0.01, kPi / 2 - 0.01);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    const Eigen::Vector3d back = rotationToRpy(rotationFromRpy(rpy[0], rpy[1], rpy[2]));
    EXPECT_LT((back - rpy).cwiseAbs().maxCoeff(), 1e-12) << rpy.transpose();
  }
}

TEST(FreeFlyer, RoundTripNearPitchPlusMinusHalfPi) {
  // Near the singularity only roll -+ yaw is well defined: compare rotations, not angles.
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-kPi, kPi);
  for (double side : {1.0, -1.0}) {
    for (double delta : {0.0, 1e-17, 1e-15, 1e-13, 1e-11, 1e-9, 1e-7, 1e-5, 1e-3}) {
      for (int i = 0; i < 20; ++i) {
        const double r = angle(rng), y = angle(rng), p = side * (kPi / 2 - delta);
        const Eigen::Matrix3d R = rotationFromRpy(r, p, y);
        const Eigen::Vector3d back = rotationToRpy(R, 0.3);
        ASSERT_TRUE(back.allFinite()) << delta;
        EXPECT_LE(std::abs(back[1]), kPi / 2);
        EXPECT_LT((rotationFromRpy(back[0], back[1], back[2]) - R).cwiseAbs().maxCoeff(), 2e-15)
            << "side " << side << " delta " << delta << " rpy " << r << " " << p << " " << y;
      }
    }
  }
}

TEST(FreeFlyer, AtTheSingularityTheYawHintIsKept) {
  for (double side : {1.0, -1.0}) {
    Eigen::Matrix3d R;       // pitch exactly +-pi/2: R = [[0, s sin(r -+ y).. ]]: build it exactly
    const double sum = 0.7;  // roll - yaw for side +1, roll + yaw for side -1
    R << 0, side * std::sin(sum), side * std::cos(sum), 0, std::cos(sum), -std::sin(sum), -side, 0,
        0;
    const Eigen::Vector3d back = rotationToRpy(R, -1.2);
    EXPECT_EQ(back[1], side * kPi / 2);
    EXPECT_EQ(back[2], -1.2);
    EXPECT_LT((rotationFromRpy(back[0], back[1], back[2]) - R).cwiseAbs().maxCoeff(), 1e-15);
  }
}

TEST(Lie, ExpSE3IsTheMatrixExponentialOfTheTwist) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double dt : {1e-9, 1e-5, 1e-3, 2e-3, 0.1, 1.0, 3.0}) {
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d v(n(rng), n(rng), n(rng)), w(n(rng), n(rng), n(rng));
      robotics::Vector6 xi;
      xi << v * dt, w * dt;
      const robotics::Pose m = robotics::expSE3(xi);
      const Eigen::Matrix4d exact = expm(twistMatrix(v, w) * dt);
      EXPECT_LT((m.linear() - exact.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 1e-14) << dt;
      const Eigen::Vector3d p = exact.topRightCorner<3, 1>();
      EXPECT_LT((m.translation() - p).cwiseAbs().maxCoeff(), 1e-14 * (1 + p.norm())) << dt;
      EXPECT_LT((robotics::expSO3(w * dt) - m.linear()).cwiseAbs().maxCoeff(), 1e-15);
    }
  }
}

TEST(Lie, LogsInvertTheExponentials) {
  std::mt19937 rng(6);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double scale : {1e-8, 1e-4, 0.1, 1.0, 3.0}) {
    for (int i = 0; i < 20; ++i) {
      robotics::Vector6 xi;
      for (int k = 0; k < 6; ++k) xi(k) = n(rng);
      xi.tail<3>() = xi.tail<3>().normalized() * std::min(scale * xi.tail<3>().norm(), 3.1);
      xi.head<3>() *= scale;
      const robotics::Vector6 back = robotics::logSE3(robotics::expSE3(xi));
      EXPECT_LT((back - xi).norm(), 1e-12 * (1 + xi.norm())) << scale;
      const Eigen::Matrix3d r = robotics::expSO3(xi.tail<3>());
      EXPECT_LT((robotics::logSO3(r) - xi.tail<3>()).norm(), 1e-12) << scale;
    }
  }
}

TEST(Lie, QuaternionsAreWxyzWithNonNegativeW) {
  const Eigen::Matrix3d r = rpyToRotation(0.3, -0.2, 2.9);
  const Eigen::Vector4d q = robotics::rotationToQuaternion(r);
  EXPECT_GE(q(0), 0.0);
  const Eigen::Quaterniond e(r);
  EXPECT_LT((q.cwiseAbs() - Eigen::Vector4d(e.w(), e.x(), e.y(), e.z()).cwiseAbs()).norm(), 1e-15);
  EXPECT_LT((robotics::quaternionToRotation(2.0 * q) - r).norm(), 1e-15);
}

TEST(Lie, OneStepMovesThePoseByTheBodyTwist) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd q(6);
  q << 0.1, -0.2, 0.8, 0.3, -1.1, 2.0;
  const Eigen::Vector3d v(n(rng), n(rng), n(rng)), w(n(rng), n(rng), n(rng));
  const Eigen::Matrix4d expected = poseOf(q) * expm(twistMatrix(v, w) * 0.05);
  robotics::Vector6 twist;
  twist << v, w;
  robotics::integrateRpyPose(q, twist, 0.05);
  EXPECT_LT((poseOf(q) - expected).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(JointModels, DifferenceInvertsIntegrate) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  const robotics::JointFreeFlyer ff;
  const robotics::JointRevolute rev{Eigen::Vector3d::UnitY()};
  for (int i = 0; i < 20; ++i) {
    double q0[6], q1[6], v[6], back[6];
    for (int k = 0; k < 6; ++k) {
      q0[k] = n(rng);
      q1[k] = q0[k];
      v[k] = n(rng);
    }
    q0[4] = q1[4] = 0.5 * q0[4];  // away from pitch = +-pi/2
    ff.integrate(q1, v, 0.1);
    ff.difference(q0, q1, back);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(back[k], 0.1 * v[k], 1e-12) << k;
    double a = q0[0];
    rev.integrate(&a, v, 0.1);
    rev.difference(q0, &a, back);
    EXPECT_NEAR(back[0], 0.1 * v[0], 1e-15);
  }
}

TEST(JointModels, TheSubspaceMapsVelocitiesOntoTheBodyTwistOfTheirTransform) {
  // S v is the body twist of the joint's motion, by finite differences of calc().
  const robotics::JointRevolute rev{Eigen::Vector3d(1, 2, -1).normalized()};
  const robotics::JointPrismatic pri{Eigen::Vector3d(0, 1, 1).normalized()};
  const robotics::Pose placement =
      robotics::rpyPose((Eigen::VectorXd(6) << 0.1, 0.2, 0.3, 0.4, -0.5, 0.6).finished());
  const double q = 0.7, v = 1.3, h = 1e-6;
  auto check = [&](const auto& joint) {
    robotics::Pose a, b;
    const double qa = q, qb = q + v * h;
    joint.calc(placement, &qa, a);
    joint.calc(placement, &qb, b);
    const robotics::Vector6 fd = robotics::logSE3(a.inverse() * b) / h;
    EXPECT_LT((fd - joint.motion(&v)).norm(), 1e-6);
    EXPECT_LT((joint.subspace() * v - joint.motion(&v)).norm(), 1e-15);
  };
  check(rev);
  check(pri);
}

}  // namespace
}  // namespace sot::test
