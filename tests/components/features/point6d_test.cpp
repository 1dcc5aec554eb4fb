// FeaturePoint6d: the error against its definition, its Jacobian against central differences
// along a random chain (fixed base, and a free flyer moved along its body twist), with
// rotation errors at random, near pi and at or near 0; errordot against a reference moving at
// a known twist; the selection.
#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

Pose rotated(const Pose& m, double angle, const Eigen::Vector3d& axis, const Eigen::Vector3d& t) {
  Pose d = Pose::Identity();
  d.linear() = Eigen::AngleAxisd(angle, axis.normalized()).toRotationMatrix();
  d.translation() = t;
  return m * d;
}

class Point6dTest : public FeatureTest, public ::testing::WithParamInterface<bool> {
 protected:
  void feed(Entity& f, const Chain& chain, const Vector& q) {
    const int tip = chain.joints() - 1;
    set(f, "position", Value(Homogeneous(chain.link(q, tip).matrix())));
    set(f, "Jq", Value(chain.jacobian(q, tip)));
  }
};

TEST_P(Point6dTest, TheJacobianIsTheDerivativeOfTheErrorAlongTheChain) {
  std::mt19937 rng(GetParam() ? 21 : 22);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Entity& f = make("FeaturePoint6d", "f");
  for (int trial = 0; trial < 2; ++trial) {
    const Chain chain = randomChain(rng, 7, GetParam());
    const Vector q = chain.randomConfiguration(rng);
    const Pose m = chain.link(q, chain.joints() - 1);
    const Eigen::Vector3d axis(u(rng), u(rng), u(rng));
    const Eigen::Vector3d offset(u(rng), u(rng), u(rng));
    const std::vector<std::pair<const char*, Pose>> references = {
        {"random", rotated(Pose::Identity(), 3.0 * u(rng), axis, offset)},
        {"near pi", rotated(m, M_PI - 1e-3, axis, offset)},
        {"near pi, other side", rotated(m, -(M_PI - 1e-3), axis, offset)},
        {"at 0", m},
        {"near 0", rotated(m, 1e-7, axis, 1e-7 * offset)}};
    for (const auto& [label, reference] : references) {
      set(f, "reference", Value(Homogeneous(reference.matrix())));
      const Matrix fd = errorJacobianFd(f, chain, q, [&](const Vector& x) { feed(f, chain, x); });
      EXPECT_LT(relativeError(mat(f, "jacobian"), fd), 1e-6) << label;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(FixedAndFloating, Point6dTest, ::testing::Values(false, true));

TEST_F(FeatureTest, Point6dErrorIsTranslationAndThetaUInTheOpPointFrame) {
  std::mt19937 rng(3);
  const Chain chain = randomChain(rng, 6, false);
  const Pose m = chain.link(chain.randomConfiguration(rng), 5);
  const Pose d = rotated(m, 2.5, Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(0.1, -0.2, 0.3));
  Entity& f = make("FeaturePoint6d", "f");
  set(f, "position", Value(Homogeneous(m.matrix())));
  set(f, "reference", Value(Homogeneous(d.matrix())));
  const Eigen::AngleAxisd err(d.linear().transpose() * m.linear());
  Vector expected(6);
  expected << m.linear().transpose() * (m.translation() - d.translation()),
      err.angle() * err.axis();
  EXPECT_LT((vec(f, "error") - expected).norm(), 1e-12);
  EXPECT_NEAR(expected.tail<3>().norm(), 2.5, 1e-12);
  EXPECT_EQ(vec(f, "errordot"), Vector(Vector::Zero(6))) << "a reference at rest";
}

TEST_F(FeatureTest, WorldTargetsAreDeclaredForViewers) {
  const auto targets = [&](const std::string& type) {
    std::vector<std::string> out;
    for (const SignalBase* s : make(type, "t" + type).signals()) {
      if (s->metadata().hasRole("target")) out.push_back(s->name());
    }
    return out;
  };
  using Names = std::vector<std::string>;
  EXPECT_EQ(targets("FeaturePoint6d"), Names{"reference"});
  EXPECT_EQ(targets("FeatureCom"), Names{"reference"});
  EXPECT_EQ(targets("FeatureVisualPoint"), Names{"target"});
  EXPECT_EQ(targets("FeaturePose"), Names{}) << "its reference is relative to frame A";
  EXPECT_EQ(targets("FeaturePosture"), Names{}) << "joint space";
}

TEST_F(FeatureTest, Point6dErrordotFollowsAMovingReference) {
  std::mt19937 rng(4);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Entity& f = make("FeaturePoint6d", "f");
  const Chain chain = randomChain(rng, 6, false);
  set(f, "position", Value(Homogeneous(chain.link(chain.randomConfiguration(rng), 5).matrix())));
  Twist xi;
  for (int i = 0; i < 6; ++i) xi(i) = u(rng);
  for (const double angle : {0.7, M_PI - 1e-2}) {
    const Pose d0 = rotated(Pose::Identity(), angle, Eigen::Vector3d(1, -1, 2), xi.head<3>());
    const Vector fd = centralDifference(
        [&](double s) {
          set(f, "reference", Value(Homogeneous(displaced(d0, xi, s).matrix())));
          return vec(f, "error");
        },
        1e-6);
    set(f, "reference", Value(Homogeneous(d0.matrix())));
    set(f, "referenceVelocity", Value(Vector(xi)));
    EXPECT_LT(relativeError(vec(f, "errordot"), fd), 1e-7) << "angle " << angle;
  }
}

TEST_F(FeatureTest, Point6dSelectionKeepsTheRowsInOrder) {
  std::mt19937 rng(5);
  const Chain chain = randomChain(rng, 7, true);
  const Vector q = chain.randomConfiguration(rng);
  Entity& f = make("FeaturePoint6d", "f");
  set(f, "position", Value(Homogeneous(chain.link(q, 6).matrix())));
  set(f, "Jq", Value(chain.jacobian(q, 6)));
  set(f, "reference",
      Value(Homogeneous(rotated(Pose::Identity(), 1, {0, 1, 0}, {1, 2, 3}).matrix())));
  set(f, "referenceVelocity", Value(Vector(Twist::LinSpaced(6, 0.1, 0.6))));
  const Vector e = vec(f, "error");
  const Matrix j = mat(f, "jacobian");
  const Vector d = vec(f, "errordot");
  set(f, "selec", Value("101011"));
  const std::vector<int> rows = {0, 2, 4, 5};
  const Vector es = vec(f, "error");
  const Matrix js = mat(f, "jacobian");
  const Vector ds = vec(f, "errordot");
  ASSERT_EQ(es.size(), 4);
  ASSERT_EQ(js.rows(), 4);
  ASSERT_EQ(js.cols(), chain.nv());
  ASSERT_EQ(ds.size(), 4);
  for (int i = 0; i < 4; ++i) {
    EXPECT_EQ(es(i), e(rows[i]));
    EXPECT_EQ(js.row(i), j.row(rows[i]));
    EXPECT_EQ(ds(i), d(rows[i]));
  }
  set(f, "selec", Value("000000"));
  EXPECT_EQ(vec(f, "error").size(), 0);
  EXPECT_EQ(mat(f, "jacobian").rows(), 0);
}

TEST_F(FeatureTest, Point6dRefusesAMalformedSelectionNamingTheSignal) {
  Entity& f = make("FeaturePoint6d", "f");
  std::string message = errorMessage([&] { set(f, "selec", Value("10101")); });
  EXPECT_NE(message.find("signal f.selec"), std::string::npos) << message;
  EXPECT_NE(message.find("expected 6 characters 0 or 1 (x y z rx ry rz)"), std::string::npos)
      << message;
  EXPECT_NE(message.find("\"10101\""), std::string::npos) << message;
  message = errorMessage([&] { set(f, "selec", Value("1111x1")); });
  EXPECT_NE(message.find("signal f.selec"), std::string::npos) << message;
  EXPECT_EQ(f.signal("selec").peek().asString(), "111111") << "unchanged by a refusal";
}

TEST_F(FeatureTest, Point6dRefusesAJacobianWithoutSixRows) {
  Entity& f = make("FeaturePoint6d", "f");
  set(f, "position", Value(Homogeneous(Homogeneous::Identity())));
  set(f, "reference", Value(Homogeneous(Homogeneous::Identity())));
  static_cast<Input<Matrix>&>(f.signal("Jq")).setConstant(Matrix::Zero(5, 7));
  const std::string message = errorMessage([&] { mat(f, "jacobian"); });
  EXPECT_NE(message.find("signal f.Jq: expected a 6 x 7 matrix, got 5 x 7"), std::string::npos)
      << message;
  EXPECT_THROW(set(f, "Jq", Value(Matrix(Matrix::Zero(5, 7)))), Error) << "its shape is declared";
}

}  // namespace
}  // namespace sot::features::test
