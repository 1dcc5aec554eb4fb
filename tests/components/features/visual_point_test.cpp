// FeatureVisualPoint: the projection against the pinhole model for both camera conventions,
// the interaction matrix against central differences of the projected point when the camera
// moves along its six body-twist directions, the Jacobian along a floating random chain, and a
// target behind the camera (no NaN, `visible` false).
#include <cmath>

#include "feature_fixture.hpp"

namespace sot::features::test {
namespace {

Params axesParams(const char* axes) {
  Params p;
  p.set("camera_axes", std::string(axes));
  return p;
}

/// A point given in the camera's optical frame (x right, y down, z forward), as the frame of
/// `position` sees it for each convention.
Eigen::Vector3d inPositionFrame(const Eigen::Vector3d& optical, bool xForward) {
  return xForward ? Eigen::Vector3d(optical.z(), -optical.x(), -optical.y()) : optical;
}

class VisualPointTest : public FeatureTest, public ::testing::WithParamInterface<const char*> {
 protected:
  bool xForward() const { return std::string(GetParam()) == "x_forward"; }
};

TEST_P(VisualPointTest, TheInteractionMatrixIsTheDerivativeAlongTheCameraTwist) {
  std::mt19937 rng(51);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Entity& f = make("FeatureVisualPoint", "f", axesParams(GetParam()));
  set(f, "Jq", Value(Matrix(Matrix::Identity(6, 6))));
  set(f, "reference", Value(Vector(Eigen::Vector2d(0.05, -0.1))));
  for (int trial = 0; trial < 4; ++trial) {
    Twist xi;
    for (int i = 0; i < 6; ++i) xi(i) = u(rng);
    const Pose camera = displaced(Pose::Identity(), xi, 2.0);
    const Eigen::Vector3d optical(0.4 * u(rng), 0.4 * u(rng), 1.25 + 0.75 * u(rng));
    set(f, "target", Value(Vector(camera * inPositionFrame(optical, xForward()))));
    set(f, "position", Value(Homogeneous(camera.matrix())));
    const Eigen::Vector2d expected(optical.x() / optical.z() - 0.05,
                                   optical.y() / optical.z() + 0.1);
    EXPECT_LT((vec(f, "error") - expected).norm(), 1e-12);
    EXPECT_TRUE(f.signal("visible").read(++t_).asBool());
    const Matrix l = mat(f, "jacobian");
    for (int k = 0; k < 6; ++k) {
      const Vector fd = centralDifference(
          [&](double s) {
            set(f, "position", Value(Homogeneous(displaced(camera, Twist::Unit(k), s).matrix())));
            return vec(f, "error");
          },
          1e-6);
      EXPECT_LT((l.col(k) - fd).norm(), 1e-7 * std::max(1.0, fd.norm())) << "direction " << k;
    }
  }
}

TEST_P(VisualPointTest, TheJacobianIsTheDerivativeAlongAFloatingChain) {
  std::mt19937 rng(52);
  const Chain chain = randomChain(rng, 6, true);
  const Vector q = chain.randomConfiguration(rng);
  const int tip = chain.joints() - 1;
  const Pose camera = chain.link(q, tip);
  Entity& f = make("FeatureVisualPoint", "f", axesParams(GetParam()));
  set(f, "target", Value(Vector(camera * inPositionFrame({0.2, -0.3, 1.5}, xForward()))));
  const Matrix fd = errorJacobianFd(f, chain, q, [&](const Vector& x) {
    set(f, "position", Value(Homogeneous(chain.link(x, tip).matrix())));
    set(f, "Jq", Value(chain.jacobian(x, tip)));
  });
  EXPECT_LT(relativeError(mat(f, "jacobian"), fd), 1e-6);
}

INSTANTIATE_TEST_SUITE_P(CameraAxes, VisualPointTest, ::testing::Values("z_forward", "x_forward"));

TEST_F(FeatureTest, VisualPointBehindTheCameraIsNotVisibleAndGivesNoNaN) {
  Entity& f = make("FeatureVisualPoint", "f");
  set(f, "position", Value(Homogeneous(Homogeneous::Identity())));
  set(f, "Jq", Value(Matrix(Matrix::Identity(6, 8))));
  set(f, "referenceVelocity", Value(Vector(Eigen::Vector2d(0.3, 0.4))));
  set(f, "target", Value(Vector(Eigen::Vector3d(0.1, 0.2, 2.0))));
  EXPECT_EQ(vec(f, "errordot"), Vector(Eigen::Vector2d(-0.3, -0.4)));
  for (const double z : {-1.0, 0.0, 0.005}) {
    set(f, "target", Value(Vector(Eigen::Vector3d(0.1, 0.2, z))));
    EXPECT_FALSE(f.signal("visible").read(++t_).asBool()) << "z " << z;
    EXPECT_EQ(vec(f, "error"), Vector(Vector::Zero(2))) << "z " << z;
    const Matrix j = mat(f, "jacobian");
    EXPECT_EQ(j, Matrix(Matrix::Zero(2, 8))) << "z " << z;
    EXPECT_EQ(vec(f, "errordot"), Vector(Vector::Zero(2))) << "z " << z;
  }
  const std::string message =
      errorMessage([&] { make("FeatureVisualPoint", "g", axesParams("y_up")); });
  EXPECT_NE(message.find("FeatureVisualPoint g: param camera_axes: expected z_forward or "
                         "x_forward, got \"y_up\""),
            std::string::npos)
      << message;
}

}  // namespace
}  // namespace sot::features::test
