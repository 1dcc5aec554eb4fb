// FeaturePose: the relative pose of two links of one random chain, B (the tip) seen from A (an
// intermediate link). Its Jacobian against central differences, with a fixed base and with a
// free flyer (whose motion moves A and B alike, so the relative pose, and those columns, must
// not change); the error against its definition; errordot from a moving reference.
#include <cmath>
#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

Pose poseFrom(double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Pose d = Pose::Identity();
  d.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  d.translation() = t;
  return d;
}

class PoseTest : public FeatureTest, public ::testing::WithParamInterface<bool> {
 protected:
  static constexpr int kA = 2;
  void feed(Entity& f, const Chain& chain, const Vector& q) {
    const int tip = chain.joints() - 1;
    set(f, "positionA", Value(Homogeneous(chain.link(q, kA).matrix())));
    set(f, "JqA", Value(chain.jacobian(q, kA)));
    set(f, "positionB", Value(Homogeneous(chain.link(q, tip).matrix())));
    set(f, "JqB", Value(chain.jacobian(q, tip)));
  }
};

TEST_P(PoseTest, TheJacobianIsTheDerivativeOfTheRelativePoseError) {
  std::mt19937 rng(GetParam() ? 31 : 32);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Entity& f = make("FeaturePose", "f");
  for (int trial = 0; trial < 2; ++trial) {
    const Chain chain = randomChain(rng, 7, GetParam());
    const Vector q = chain.randomConfiguration(rng);
    const Pose ab = chain.link(q, kA).inverse() * chain.link(q, chain.joints() - 1);
    const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    const Eigen::Vector3d offset(u(rng), u(rng), u(rng));
    const std::vector<std::pair<const char*, Pose>> references = {
        {"random", poseFrom(3.0 * u(rng), axis, offset)},
        {"near pi", ab * poseFrom(M_PI - 1e-3, axis, offset)},
        {"at 0", ab}};
    for (const auto& [label, reference] : references) {
      set(f, "reference", Value(Homogeneous(reference.matrix())));
      const Matrix fd = errorJacobianFd(f, chain, q, [&](const Vector& x) { feed(f, chain, x); });
      const Matrix j = mat(f, "jacobian");
      EXPECT_LT(relativeError(j, fd), 1e-6) << label;
      if (GetParam()) {
        EXPECT_LT(j.leftCols<6>().norm(), 1e-12) << "the free flyer moves A and B alike";
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, PoseTest, ::testing::Values(false, true));

TEST_F(FeatureTest, PoseErrorIsThatOfBInAAgainstTheReference) {
  const Pose a = poseFrom(0.4, {1, 0, 1}, {0.5, 0, 1});
  const Pose b = poseFrom(-1.2, {0, 1, 1}, {0.2, 0.3, 0.4});
  const Pose d = poseFrom(2.0, {1, 1, 0}, {0, 0.1, 0});
  Entity& f = make("FeaturePose", "f");
  set(f, "positionA", Value(Homogeneous(a.matrix())));
  set(f, "positionB", Value(Homogeneous(b.matrix())));
  set(f, "reference", Value(Homogeneous(d.matrix())));
  const Pose ab = a.inverse() * b;
  const Eigen::AngleAxisd err(d.linear().transpose() * ab.linear());
  Vector expected(6);
  expected << ab.linear().transpose() * (ab.translation() - d.translation()),
      err.angle() * err.axis();
  EXPECT_LT((vec(f, "error") - expected).norm(), 1e-12);
  set(f, "selec", Value("000111"));
  EXPECT_LT((vec(f, "error") - expected.tail<3>()).norm(), 1e-12);
}

TEST_F(FeatureTest, PoseSelectionKeepsTheJacobiansRowsInOrder) {
  Entity& f = make("FeaturePose", "f");
  set(f, "positionA", Value(Homogeneous(poseFrom(0.4, {1, 0, 1}, {0.5, 0, 1}).matrix())));
  set(f, "positionB", Value(Homogeneous(poseFrom(-1.2, {0, 1, 1}, {0.2, 0.3, 0.4}).matrix())));
  set(f, "reference", Value(Homogeneous(poseFrom(2.0, {1, 1, 0}, {0, 0.1, 0}).matrix())));
  Matrix ja(6, 5), jb(6, 5);
  for (Eigen::Index i = 0; i < ja.size(); ++i) {
    ja.data()[i] = std::sin(1.0 + static_cast<double>(i));
    jb.data()[i] = std::cos(2.0 * static_cast<double>(i));
  }
  set(f, "JqA", Value(ja));
  set(f, "JqB", Value(jb));
  const Matrix full = mat(f, "jacobian");
  ASSERT_EQ(full.rows(), 6);
  set(f, "selec", Value("101011"));
  const Matrix part = mat(f, "jacobian");
  ASSERT_EQ(part.rows(), 4);
  const int rows[] = {0, 2, 4, 5};
  for (int i = 0; i < 4; ++i) EXPECT_LT((part.row(i) - full.row(rows[i])).norm(), 1e-14) << i;
}

TEST_F(FeatureTest, PoseErrordotFollowsAMovingReference) {
  const Pose a = poseFrom(0.4, {1, 0, 1}, {0.5, 0, 1});
  const Pose b = poseFrom(-1.2, {0, 1, 1}, {0.2, 0.3, 0.4});
  const Pose d0 = poseFrom(2.8, {1, 1, 0}, {0, 0.1, 0});
  Twist xi;
  xi << 0.3, -0.2, 0.5, 0.7, 0.1, -0.4;
  Entity& f = make("FeaturePose", "f");
  set(f, "positionA", Value(Homogeneous(a.matrix())));
  set(f, "positionB", Value(Homogeneous(b.matrix())));
  const Vector fd = centralDifference(
      [&](double s) {
        set(f, "reference", Value(Homogeneous(displaced(d0, xi, s).matrix())));
        return vec(f, "error");
      },
      1e-6);
  set(f, "reference", Value(Homogeneous(d0.matrix())));
  EXPECT_EQ(vec(f, "errordot"), Vector(Vector::Zero(6)));
  set(f, "referenceVelocity", Value(Vector(xi)));
  EXPECT_LT(relativeError(vec(f, "errordot"), fd), 1e-7);
}

TEST_F(FeatureTest, PoseRefusesJacobiansOfDifferentWidths) {
  Entity& f = make("FeaturePose", "f");
  for (const char* s : {"positionA", "positionB", "reference"}) {
    set(f, s, Value(Homogeneous(Homogeneous::Identity())));
  }
  set(f, "JqA", Value(Matrix(Matrix::Zero(6, 7))));
  set(f, "JqB", Value(Matrix(Matrix::Zero(6, 8))));
  const std::string message = errorMessage([&] { mat(f, "jacobian"); });
  EXPECT_NE(message.find("signal f.JqB: expected a 6 x 7 matrix, got 6 x 8"), std::string::npos)
      << message;
}

}  // namespace
}  // namespace sot::features::test
