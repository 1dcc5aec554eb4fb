// The test chain itself first: its body Jacobians and centre-of-mass Jacobian against central
// differences of its poses, so that the features' checks rest on verified inputs. Then the
// rotation algebra the features share, against Eigen's angle-axis and central differences.
#include <gtest/gtest.h>

#include <lie.hpp>

#include "chain.hpp"

namespace sot::features::test {
namespace {

class ChainTest : public ::testing::TestWithParam<bool> {};

TEST_P(ChainTest, BodyJacobiansMatchCentralDifferencesOfThePoses) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 3; ++trial) {
    const Chain chain = randomChain(rng, 7, GetParam());
    const Vector q = chain.randomConfiguration(rng);
    const double h = 1e-6;
    for (int i = 0; i < chain.joints(); ++i) {
      Matrix fd(6, chain.nv());
      for (int k = 0; k < chain.nv(); ++k) {
        fd.col(k) = bodyVelocity(chain.link(chain.move(q, k, -h), i), chain.link(q, i),
                                 chain.link(chain.move(q, k, h), i), h);
      }
      EXPECT_LT(relativeError(chain.jacobian(q, i), fd), 1e-7) << "link " << i;
    }
    Matrix fd(3, chain.nv());
    for (int k = 0; k < chain.nv(); ++k) {
      fd.col(k) =
          centralDifference([&](double s) { return Vector(chain.com(chain.move(q, k, s))); }, h);
    }
    EXPECT_LT(relativeError(chain.jcom(q), fd), 1e-7);
  }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, ChainTest, ::testing::Values(false, true));

TEST(Chain, RollPitchYawRoundTrips) {
  const Eigen::Matrix3d r = rpyToRotation(0.3, -0.7, 2.5);
  EXPECT_LT((rotationToRpy(r) - Eigen::Vector3d(0.3, -0.7, 2.5)).norm(), 1e-14);
  const Eigen::Matrix3d expected = (Eigen::AngleAxisd(2.5, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitY()) *
                                    Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()))
                                       .toRotationMatrix();
  EXPECT_LT((r - expected).norm(), 1e-14);
}

TEST(Lie, ThetaUMatchesTheAngleAxisFromZeroToPi) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double angle : {0.0, 1e-12, 1e-7, 1e-3, 0.5, 2.0, M_PI - 1e-3, M_PI - 1e-8}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    EXPECT_LT((logSO3(r) - angle * axis).norm(), 1e-12) << "angle " << angle;
  }
}

TEST(Lie, TheInverseRightJacobianIsTheDerivativeOfTheLogMap) {
  std::mt19937 rng(6);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double angle : {0.0, 1e-5, 0.8, 2.9, M_PI - 1e-3}) {
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Matrix3d r = Eigen::AngleAxisd(angle, axis).toRotationMatrix();
    Eigen::Matrix3d fd;
    for (int k = 0; k < 3; ++k) {
      fd.col(k) = centralDifference(
          [&](double s) {
            return Vector(
                logSO3(r * Eigen::AngleAxisd(s, Eigen::Vector3d::Unit(k)).toRotationMatrix()));
          },
          1e-6);
    }
    EXPECT_LT((inverseRightJacobian(angle * axis) - fd).norm(), 1e-8) << "angle " << angle;
  }
}

}  // namespace
}  // namespace sot::features::test
