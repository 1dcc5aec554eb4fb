#include "lie.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace sot::features {

Matrix3 skew(const Vector3& w) {
  Matrix3 s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

Vector3 logSO3(const Matrix3& r) {
  Eigen::Quaterniond q(r);
  // q and -q are the same rotation: w >= 0 gives theta = 2 atan2(|v|, w) in [0, pi].
  if (q.w() < 0.0) q.coeffs() = -q.coeffs();
  const double n = q.vec().norm();
  const double w = q.w();
  // theta / |v|, by its series where |v| vanishes (next term O(|v|^4)).
  const double f = n < 1e-6 ? 2.0 / w * (1.0 - n * n / (3.0 * w * w)) : 2.0 * std::atan2(n, w) / n;
  return f * q.vec();
}

Matrix3 inverseRightJacobian(const Vector3& phi) {
  const double theta = phi.norm();
  // c = (1 - (theta/2) cot(theta/2)) / theta^2; its series near 0, where both terms cancel.
  double c;
  if (theta < 1e-3) {
    const double t2 = theta * theta;
    c = 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  } else {
    const double half = 0.5 * theta;
    c = (1.0 - half * std::cos(half) / std::sin(half)) / (theta * theta);
  }
  const Matrix3 a = skew(phi);
  return Matrix3::Identity() + 0.5 * a + c * a * a;
}

Matrix6 adjoint(const Matrix3& r, const Vector3& p) {
  Matrix6 ad;
  ad.topLeftCorner<3, 3>() = r;
  ad.topRightCorner<3, 3>() = skew(p) * r;
  ad.bottomLeftCorner<3, 3>().setZero();
  ad.bottomRightCorner<3, 3>() = r;
  return ad;
}

void poseError(const Homogeneous& current, const Homogeneous& desired, PoseError& out,
               bool derivatives) {
  const Matrix3 r = current.topLeftCorner<3, 3>();
  const Matrix3 rd = desired.topLeftCorner<3, 3>();
  const Matrix3 rerr = rd.transpose() * r;
  const Vector3 et =
      r.transpose() * (current.topRightCorner<3, 1>() - desired.topRightCorner<3, 1>());
  const Vector3 phi = logSO3(rerr);
  out.error << et, phi;
  if (!derivatives) return;
  // Current frame moved by (v, w): p' = R v and R' = R [w]x give et' = v + et x w; Rerr
  // becomes Rerr exp(w), whose log moves by Jr^-1 w (exact, not the small-angle identity).
  const Matrix3 jinv = inverseRightJacobian(phi);
  out.dCurrent.topLeftCorner<3, 3>().setIdentity();
  out.dCurrent.topRightCorner<3, 3>() = skew(et);
  out.dCurrent.bottomLeftCorner<3, 3>().setZero();
  out.dCurrent.bottomRightCorner<3, 3>() = jinv;
  // Desired frame moved by (vd, wd): pd' = Rd vd, and Rerr becomes exp(-wd) Rerr, that is
  // Rerr exp(-Rerr^T wd).
  out.dDesired.topLeftCorner<3, 3>() = -rerr.transpose();
  out.dDesired.topRightCorner<3, 3>().setZero();
  out.dDesired.bottomLeftCorner<3, 3>().setZero();
  out.dDesired.bottomRightCorner<3, 3>() = -jinv * rerr.transpose();
}

}  // namespace sot::features
