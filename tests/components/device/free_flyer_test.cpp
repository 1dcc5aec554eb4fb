// The free flyer's maths: roll-pitch-yaw both ways, also at and near pitch = +-pi/2, and the
// SE(3) exponential against the 4x4 matrix exponential.
#include <free_flyer.hpp>

#include "device_fixture.hpp"

namespace sot::test {
namespace {

using device::integrateFreeFlyer;
using device::rotationToRpy;
using device::rpyToRotation;
using device::se3Exp;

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

TEST(FreeFlyer, Se3ExpIsTheMatrixExponentialOfTheTwist) {
  std::mt19937 rng(4);
  std::normal_distribution<double> n(0.0, 1.0);
  for (double dt : {1e-9, 1e-5, 1e-3, 2e-3, 0.1, 1.0, 3.0}) {
    for (int i = 0; i < 10; ++i) {
      const Eigen::Vector3d v(n(rng), n(rng), n(rng)), w(n(rng), n(rng), n(rng));
      Eigen::Matrix3d rotation, V;
      se3Exp(w, dt, rotation, V);
      const Eigen::Matrix4d exact = expm(twistMatrix(v, w) * dt);
      EXPECT_LT((rotation - exact.topLeftCorner<3, 3>()).cwiseAbs().maxCoeff(), 1e-14) << dt;
      const Eigen::Vector3d p = exact.topRightCorner<3, 1>();
      EXPECT_LT((V * v * dt - p).cwiseAbs().maxCoeff(), 1e-14 * (1 + p.norm())) << dt;
    }
  }
}

TEST(FreeFlyer, OneStepMovesThePoseByTheBodyTwist) {
  std::mt19937 rng(5);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd q(6);
  q << 0.1, -0.2, 0.8, 0.3, -1.1, 2.0;
  const Eigen::Vector3d v(n(rng), n(rng), n(rng)), w(n(rng), n(rng), n(rng));
  const Eigen::Matrix4d expected = poseOf(q) * expm(twistMatrix(v, w) * 0.05);
  integrateFreeFlyer(q, v, w, 0.05);
  EXPECT_LT((poseOf(q) - expected).cwiseAbs().maxCoeff(), 1e-14);
}

}  // namespace
}  // namespace sot::test
