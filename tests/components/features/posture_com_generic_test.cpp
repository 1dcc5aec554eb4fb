// FeaturePosture, FeatureCom and FeatureGeneric: the selection rules, the Jacobians against
// central differences along a random chain (the free flyer moved along its body twist),
// errordot from a moving reference, and the size checks.
#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

Params postureParams(bool floating, const std::string& dofs = "") {
  Params p;
  p.set("floating_base", floating);
  if (!dofs.empty()) p.set("dofs", dofs);
  return p;
}

TEST_F(FeatureTest, PostureLeavesTheFreeFlyerOutByDefault) {
  std::mt19937 rng(41);
  const Chain chain = randomChain(rng, 5, true);
  const Vector q = chain.randomConfiguration(rng);
  const Vector q0 = chain.randomConfiguration(rng);
  Entity& f = make("FeaturePosture", "f", postureParams(true));
  Entity& g = make("FeaturePosture", "g", postureParams(false));
  for (Entity* e : {&f, &g}) {
    set(*e, "state", Value(q));
    set(*e, "posture", Value(q0));
  }
  EXPECT_EQ(vec(f, "error"), Vector(q.tail(5) - q0.tail(5)));
  Matrix selection = Matrix::Zero(5, 11);
  selection.rightCols(5).setIdentity();
  EXPECT_EQ(mat(f, "jacobian"), selection);
  EXPECT_EQ(vec(g, "error"), Vector(q - q0)) << "without a free flyer, every coordinate";
  EXPECT_EQ(mat(g, "jacobian"), Matrix(Matrix::Identity(11, 11)));
  EXPECT_EQ(vec(f, "errordot"), Vector(Vector::Zero(5)));
}

TEST_F(FeatureTest, PostureJacobianIsExactOnTheFreeFlyerToo) {
  std::mt19937 rng(42);
  const Chain chain = randomChain(rng, 6, true);
  for (const std::string dofs : {"111111111111", "101011010011", "000111000001"}) {
    Entity& f = make("FeaturePosture", "f", postureParams(true, dofs));
    const Vector q = chain.randomConfiguration(rng);
    set(f, "posture", Value(chain.randomConfiguration(rng)));
    const Matrix fd =
        errorJacobianFd(f, chain, q, [&](const Vector& x) { set(f, "state", Value(x)); });
    EXPECT_LT(relativeError(mat(f, "jacobian"), fd), 1e-7) << dofs;
    pool_.remove("f");
  }
}

TEST_F(FeatureTest, PostureErrordotFollowsAMovingPostureAndSizesAreChecked) {
  std::mt19937 rng(43);
  const Chain chain = randomChain(rng, 4, false);
  Entity& f = make("FeaturePosture", "f", postureParams(false, "1011"));
  set(f, "state", Value(chain.randomConfiguration(rng)));
  const Vector q0 = chain.randomConfiguration(rng);
  const Vector dq0 = chain.randomConfiguration(rng);
  const Vector fd = centralDifference(
      [&](double s) {
        set(f, "posture", Value(Vector(q0 + s * dq0)));
        return vec(f, "error");
      },
      1e-6);
  set(f, "postureDot", Value(dq0));
  EXPECT_LT(relativeError(vec(f, "errordot"), fd), 1e-9);
  EXPECT_EQ(vec(f, "errordot").size(), 3);
  set(f, "state", Value(Vector(Vector::Zero(5))));
  std::string message = errorMessage([&] { vec(f, "error"); });
  EXPECT_NE(message.find("signal f.posture: expected size 5, got 4"), std::string::npos) << message;
  set(f, "posture", Value(Vector(Vector::Zero(5))));
  message = errorMessage([&] { vec(f, "error"); });
  EXPECT_NE(message.find("signal f.state: size 5, but param dofs has 4 characters"),
            std::string::npos)
      << message;
  message = errorMessage([&] { make("FeaturePosture", "g", postureParams(false, "10a1")); });
  EXPECT_NE(message.find("param dofs: expected characters 0 or 1, got \"10a1\""), std::string::npos)
      << message;
}

TEST_F(FeatureTest, ComJacobianMatchesCentralDifferencesAlongAFloatingChain) {
  std::mt19937 rng(44);
  const Chain chain = randomChain(rng, 7, true);
  const Vector q = chain.randomConfiguration(rng);
  Entity& f = make("FeatureCom", "f");
  set(f, "reference", Value(Vector(Eigen::Vector3d(0.1, 0.2, 0.3))));
  const auto feed = [&](const Vector& x) {
    set(f, "com", Value(Vector(chain.com(x))));
    set(f, "Jcom", Value(chain.jcom(x)));
  };
  feed(q);
  EXPECT_EQ(vec(f, "error"), Vector(chain.com(q) - Eigen::Vector3d(0.1, 0.2, 0.3)));
  for (const char* selec : {"111", "101", "010"}) {
    set(f, "selec", Value(selec));
    const Matrix fd = errorJacobianFd(f, chain, q, feed);
    EXPECT_EQ(mat(f, "jacobian").rows(), fd.rows()) << selec;
    EXPECT_LT(relativeError(mat(f, "jacobian"), fd), 1e-7) << selec;
  }
  EXPECT_NE(errorMessage([&] { set(f, "selec", Value("1111")); }).find("signal f.selec"),
            std::string::npos);
}

TEST_F(FeatureTest, ComErrordotFollowsAMovingReference) {
  Entity& f = make("FeatureCom", "f");
  set(f, "com", Value(Vector(Eigen::Vector3d(1, 2, 3))));
  const Eigen::Vector3d r0(0.5, -0.5, 0.2), dr(0.3, 0.7, -0.1);
  const Vector fd = centralDifference(
      [&](double s) {
        set(f, "reference", Value(Vector(r0 + s * dr)));
        return vec(f, "error");
      },
      1e-6);
  EXPECT_EQ(vec(f, "errordot"), Vector(Vector::Zero(3)));
  set(f, "referenceVelocity", Value(Vector(dr)));
  EXPECT_LT(relativeError(vec(f, "errordot"), fd), 1e-9);
  set(f, "selec", Value("011"));
  EXPECT_EQ(vec(f, "errordot"), Vector(-dr.tail<2>()));
}

TEST_F(FeatureTest, GenericPassesItsInputsThroughExactly) {
  std::mt19937 rng(45);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector e(4);
  Matrix j(4, 9);
  for (int i = 0; i < e.size(); ++i) e(i) = u(rng);
  for (int i = 0; i < j.size(); ++i) j(i) = u(rng);
  Entity& f = make("FeatureGeneric", "f");
  set(f, "errorIN", Value(e));
  set(f, "jacobianIN", Value(j));
  EXPECT_EQ(vec(f, "error"), e);
  EXPECT_EQ(mat(f, "jacobian"), j);
  EXPECT_EQ(vec(f, "errordot"), Vector(Vector::Zero(4))) << "no errordotIN";
  set(f, "errordotIN", Value(Vector(-e)));
  EXPECT_EQ(vec(f, "errordot"), Vector(-e));
  set(f, "errordotIN", Value(Vector(Vector::Zero(3))));
  std::string message = errorMessage([&] { vec(f, "errordot"); });
  EXPECT_NE(message.find("signal f.errordotIN: expected size 4, got 3"), std::string::npos)
      << message;
  set(f, "jacobianIN", Value(Matrix(Matrix::Zero(3, 9))));
  message = errorMessage([&] { mat(f, "jacobian"); });
  EXPECT_NE(message.find("signal f.jacobianIN: expected a 4 x 9 matrix, got 3 x 9"),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace sot::features::test
