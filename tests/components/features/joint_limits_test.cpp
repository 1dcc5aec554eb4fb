// FeatureJointLimits: no error inside the band, an error in the band near each limit whose
// sign makes a task (v = -gain J^T e) push the joint away from the limit, unit Jacobian rows
// exactly for the joints in a band (checked by central differences), and unbounded
// coordinates that never count.
#include <limits>

#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

constexpr double kBig = std::numeric_limits<double>::max();

class JointLimitsTest : public FeatureTest {
 protected:
  JointLimitsTest() {
    Params p;
    p.set("threshold", 0.1);
    f_ = &make("FeatureJointLimits", "f", p);
    lower_ << -kBig, -1.0, -2.0, 0.5, -kBig, 0.0;
    upper_ << kBig, 1.0, 0.0, 2.5, kBig, 0.0;
    set(*f_, "lowerJl", Value(Vector(lower_)));
    set(*f_, "upperJl", Value(Vector(upper_)));
  }
  Entity* f_ = nullptr;
  Eigen::Matrix<double, 6, 1> lower_, upper_;
};

TEST_F(JointLimitsTest, NoErrorInsideTheBand) {
  Eigen::Matrix<double, 6, 1> q;
  q << 1e300, 0.79, -1.0, 1.71, -3.0, 0.0;
  set(*f_, "joint", Value(Vector(q)));
  EXPECT_EQ(vec(*f_, "error"), Vector(Vector::Zero(6)));
  EXPECT_EQ(mat(*f_, "jacobian"), Matrix(Matrix::Zero(6, 6)));
  EXPECT_EQ(vec(*f_, "errordot"), Vector(Vector::Zero(6)));
}

TEST_F(JointLimitsTest, InTheBandTheErrorIsThePenetrationAndPushesOutward) {
  // Bands: joint 1 [-1, -0.8] and [0.8, 1]; joint 2 [-2, -1.8] and [-0.2, 0]; joint 3
  // [0.5, 0.7] and [2.3, 2.5]; joint 5 is locked at 0 and pushed back from 0.3.
  Eigen::Matrix<double, 6, 1> q;
  q << 0.0, 0.95, -1.9, 2.6, 0.0, 0.3;
  set(*f_, "joint", Value(Vector(q)));
  Eigen::Matrix<double, 6, 1> expected;
  expected << 0.0, 0.95 - 0.8, -1.9 + 1.8, 2.6 - 2.3, 0.0, 0.3;
  EXPECT_LT((vec(*f_, "error") - expected).norm(), 1e-15);
  const Matrix j = mat(*f_, "jacobian");
  Matrix active = Matrix::Zero(6, 6);
  for (const int i : {1, 2, 3, 5}) active(i, i) = 1.0;
  EXPECT_EQ(j, active);
  // A task's step moves each joint in a band away from its limit, towards the band's edge.
  const Vector step = -0.5 * j.transpose() * vec(*f_, "error");
  EXPECT_LT(step(1), 0.0) << "near the upper limit: down";
  EXPECT_GT(step(2), 0.0) << "near the lower limit: up";
  EXPECT_LT(step(3), 0.0) << "past the upper limit: down";
  EXPECT_LT(step(5), 0.0) << "past a locked joint's limit: back";
  Matrix fd(6, 6);
  for (int k = 0; k < 6; ++k) {
    fd.col(k) = centralDifference(
        [&](double s) {
          Eigen::Matrix<double, 6, 1> x = q;
          x(k) += s;
          set(*f_, "joint", Value(Vector(x)));
          return vec(*f_, "error");
        },
        1e-7);
  }
  EXPECT_LT((fd - j).cwiseAbs().maxCoeff(), 1e-8);
}

TEST_F(JointLimitsTest, SizesAndLimitsAreChecked) {
  set(*f_, "joint", Value(Vector(Vector::Zero(5))));
  std::string message = errorMessage([&] { vec(*f_, "error"); });
  EXPECT_NE(message.find("signal f.upperJl: expected size 5, got 6"), std::string::npos) << message;
  set(*f_, "joint", Value(Vector(Vector::Zero(6))));
  lower_(1) = 2.0;
  set(*f_, "lowerJl", Value(Vector(lower_)));
  message = errorMessage([&] { vec(*f_, "error"); });
  EXPECT_NE(message.find("signal f.lowerJl: coordinate 1 has lowerJl 2 above upperJl 1"),
            std::string::npos)
      << message;
  Params p;
  p.set("threshold", 0.7);
  message = errorMessage([&] { make("FeatureJointLimits", "g", p); });
  EXPECT_NE(message.find("param threshold must be in (0, 0.5], got 0.7"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace sot::features::test
