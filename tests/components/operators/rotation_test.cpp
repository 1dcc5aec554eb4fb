// The rotation parametrisations against independent constructions (Eigen's angle-axis products
// and quaternion class, the textbook quaternion formula) and in round trips, on seeded random
// rotations, near the roll-pitch-yaw singularity and near theta = pi.
#include <rotation.hpp>

#include "operators_test_support.hpp"

namespace sot::operators {
namespace {

using Eigen::AngleAxisd;
using Eigen::Vector3d;

using test::rpyByAxes;
using test::textbookQuaternion;

double distance(const Rotation& a, const Rotation& b) { return (a - b).norm(); }

TEST(Rotation, RollPitchYawIsRzRyRxAndRoundTrips) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), pitch(-M_PI / 2, M_PI / 2);
  for (int i = 0; i < 500; ++i) {
    const Vector3d rpy(angle(rng), pitch(rng), angle(rng));
    const Rotation r = rpyToRotation(rpy);
    EXPECT_LT(distance(r, rpyByAxes(rpy)), 1e-14);
    EXPECT_LT((rotationToRpy(r) - rpy).norm(), 1e-12) << rpy.transpose();
    const Rotation any = test::randomRotation(rng);
    const Vector3d back = rotationToRpy(any);
    EXPECT_LE(std::abs(back(1)), M_PI / 2);
    EXPECT_LT(distance(rpyByAxes(back), any), 1e-14);
  }
}

TEST(Rotation, RollPitchYawNearAndAtTheSingularity) {
  std::mt19937 rng(12);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  for (double sign : {-1.0, 1.0}) {
    for (double gap : {0.0, 1e-15, 1e-12, 1e-9, 1e-6, 1e-3}) {
      for (int i = 0; i < 50; ++i) {
        const Vector3d rpy(angle(rng), sign * (M_PI / 2 - gap), angle(rng));
        const Rotation r = rpyByAxes(rpy);
        const Vector3d back = rotationToRpy(r);
        // The angles are not unique there; the rotation they give is.
        EXPECT_LT(distance(rpyToRotation(back), r), 1e-13) << gap << " " << rpy.transpose();
        EXPECT_NEAR(back(1), rpy(1), 1e-7);
      }
    }
  }
}

TEST(Rotation, QuaternionsAgreeWithTheTextbookFormula) {
  std::mt19937 rng(13);
  for (int i = 0; i < 500; ++i) {
    const Rotation r = test::randomRotation(rng);
    const Eigen::Vector4d q = rotationToQuaternion(r);
    EXPECT_NEAR(q.norm(), 1.0, 1e-15);
    EXPECT_GE(q(0), 0.0);
    EXPECT_LT(distance(textbookQuaternion(q), r), 1e-14);
    // A quaternion of any norm and either sign: the rotation of its direction.
    const Eigen::Vector4d scaled = (i % 2 == 0 ? -3.5 : 0.25) * q;
    EXPECT_LT(distance(quaternionToRotation(scaled), r), 1e-14);
  }
}

TEST(Rotation, ThetaUAgreesWithEigenAngleAxis) {
  std::mt19937 rng(14);
  for (int i = 0; i < 500; ++i) {
    const Rotation r = test::randomRotation(rng);
    const Vector3d u = rotationToUTheta(r);
    const AngleAxisd reference(r);
    EXPECT_LT((u - reference.angle() * reference.axis()).norm(), 1e-12);
    EXPECT_LT(distance(uThetaToRotation(u), r), 1e-14);
    EXPECT_LT(distance(uThetaToRotation(u), AngleAxisd(u.norm(), u.normalized()).matrix()), 1e-14);
  }
  EXPECT_EQ(rotationToUTheta(Rotation::Identity()), Vector3d::Zero());
  EXPECT_EQ(uThetaToRotation(Vector3d::Zero()), Rotation::Identity());
}

TEST(Rotation, ThetaUNearPiAndNearZero) {
  std::mt19937 rng(15);
  for (double gap : {0.0, 1e-14, 1e-10, 1e-7, 1e-4, 1e-2, 0.5}) {
    for (int i = 0; i < 50; ++i) {
      const Vector3d axis = test::randomUnit(rng);
      const double theta = M_PI - gap;
      const Rotation r = AngleAxisd(theta, axis).toRotationMatrix();
      const Vector3d u = rotationToUTheta(r);
      EXPECT_NEAR(u.norm(), theta, 1e-9) << gap;
      EXPECT_LT(distance(uThetaToRotation(u), r), 1e-13) << gap;
      // Below pi the sign is determined; at pi both are right.
      if (gap >= 1e-10) {
        EXPECT_LT((u - theta * axis).norm(), 1e-9) << gap;
      }
    }
  }
  for (double theta : {1e-300, 1e-12, 1e-7, 1e-5}) {
    const Vector3d axis = test::randomUnit(rng);
    const Rotation r = AngleAxisd(theta, axis).toRotationMatrix();
    EXPECT_LT((uThetaToRotation(theta * axis) - r).norm(), 1e-15);
    EXPECT_LT((rotationToUTheta(r) - theta * axis).norm(), 1e-16 + 1e-9 * theta);
  }
}

TEST(Rotation, EveryParametrisationRoundTripsThroughTheOthers) {
  std::mt19937 rng(16);
  for (int i = 0; i < 300; ++i) {
    const Rotation r = test::randomRotation(rng);
    // RPY -> matrix -> quaternion -> matrix -> theta-u -> matrix -> RPY
    const Rotation viaQuaternion = quaternionToRotation(rotationToQuaternion(r));
    const Rotation viaUTheta = uThetaToRotation(rotationToUTheta(viaQuaternion));
    const Vector3d rpy = rotationToRpy(viaUTheta);
    EXPECT_LT(distance(rpyToRotation(rpy), r), 1e-13);
    EXPECT_LT((rpy - rotationToRpy(r)).norm(), 1e-10);
  }
}

}  // namespace
}  // namespace sot::operators
