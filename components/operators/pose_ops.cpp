#include "pose_ops.hpp"

#include <Eigen/LU>
#include <cmath>
#include <string>

namespace sot::operators {

namespace {

// Below this norm a quaternion has no reliable direction: refused rather than blown up.
constexpr double kMinQuaternionNorm = 1e-9;
// Below this |det| the 3x3 part of a homogeneous matrix is taken as singular.
constexpr double kMinDeterminant = 1e-12;

}  // namespace

Rotation QuaternionCode::decode(const Fixed<4>& q, const char* signal) {
  if (!(q.norm() >= kMinQuaternionNorm)) {
    fail(signal, "the quaternion (qw, qx, qy, qz) is zero, expected a unit quaternion");
    return Rotation::Identity();
  }
  return quaternionToRotation(q);
}

void InverseOfMatrixHomo::operator()(const Homogeneous& m, Homogeneous& y) const {
  if (m.row(3) != Eigen::RowVector4d(0, 0, 0, 1)) {
    fail("sin", "not a homogeneous matrix: its last row is not (0, 0, 0, 1)");
    return;
  }
  const Eigen::Matrix3d a = m.topLeftCorner<3, 3>();
  const double det = a.determinant();
  if (!(std::abs(det) >= kMinDeterminant)) {
    fail("sin", "not invertible: its 3x3 part has determinant %g", det);
    return;
  }
  const Eigen::Matrix3d inv = a.inverse();
  y.setIdentity();
  y.topLeftCorner<3, 3>() = inv;
  y.topRightCorner<3, 1>() = -inv * m.topRightCorner<3, 1>();
}

}  // namespace sot::operators
