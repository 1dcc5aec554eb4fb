#include <cmath>
#include <limits>
#include <robotics/lie.hpp>

namespace sot::robotics {

namespace {

// Below this angle the closed forms lose digits to cancellation: their Taylor series instead.
constexpr double kSmallAngle = 1e-2;
// Where cos(pitch) is rounding noise, yaw and roll cannot be told apart in the rotation: any yaw
// then rebuilds the rotation to within 2 cos(pitch), so only there is the hint used.
constexpr double kGimbalLock = std::numeric_limits<double>::epsilon();

/// sin t / t, (1 - cos t) / t^2 and (t - sin t) / t^3 at t = |phi|.
struct RodriguesCoefficients {
  double a, b, c;
};

RodriguesCoefficients rodrigues(const Vector3& phi) {
  const double t2 = phi.squaredNorm();
  if (t2 < kSmallAngle * kSmallAngle) {
    return {1.0 - t2 / 6.0 * (1.0 - t2 / 20.0), 0.5 - t2 / 24.0 * (1.0 - t2 / 30.0),
            1.0 / 6.0 - t2 / 120.0 * (1.0 - t2 / 42.0)};
  }
  const double t = std::sqrt(t2);
  const double s = std::sin(t);
  const double h = std::sin(0.5 * t);
  // 2 sin^2(t/2) rather than 1 - cos t: no cancellation.
  return {s / t, 2.0 * h * h / t2, (t - s) / (t2 * t)};
}

/// (1 - (t/2) cot(t/2)) / t^2, shared by V^-1 and Jr^-1; its series where both terms cancel.
double inverseJacobianCoefficient(const Vector3& phi) {
  const double t = phi.norm();
  if (t < 1e-3) {
    const double t2 = t * t;
    return 1.0 / 12.0 + t2 / 720.0 + t2 * t2 / 30240.0;
  }
  const double half = 0.5 * t;
  return (1.0 - half * std::cos(half) / std::sin(half)) / (t * t);
}

}  // namespace

Matrix3 skew(const Vector3& w) {
  Matrix3 s;
  s << 0.0, -w.z(), w.y(), w.z(), 0.0, -w.x(), -w.y(), w.x(), 0.0;
  return s;
}

Matrix3 expSO3(const Vector3& phi) {
  const RodriguesCoefficients k = rodrigues(phi);
  const Matrix3 s = skew(phi);
  return Matrix3::Identity() + k.a * s + k.b * s * s;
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

Matrix3 leftJacobianSO3(const Vector3& phi) {
  const RodriguesCoefficients k = rodrigues(phi);
  const Matrix3 s = skew(phi);
  return Matrix3::Identity() + k.b * s + k.c * s * s;
}

Matrix3 inverseRightJacobianSO3(const Vector3& phi) {
  const Matrix3 s = skew(phi);
  return Matrix3::Identity() + 0.5 * s + inverseJacobianCoefficient(phi) * s * s;
}

Pose expSE3(const Vector6& xi) {
  const Vector3 phi = xi.tail<3>();
  const RodriguesCoefficients k = rodrigues(phi);
  const Matrix3 s = skew(phi);
  const Matrix3 s2 = s * s;
  Pose m = Pose::Identity();
  m.linear() = Matrix3::Identity() + k.a * s + k.b * s2;
  m.translation() = (Matrix3::Identity() + k.b * s + k.c * s2) * xi.head<3>();
  return m;
}

Vector6 logSE3(const Pose& m) {
  const Vector3 phi = logSO3(m.linear());
  const Matrix3 s = skew(phi);
  const Matrix3 vInverse = Matrix3::Identity() - 0.5 * s + inverseJacobianCoefficient(phi) * s * s;
  Vector6 xi;
  xi << vInverse * m.translation(), phi;
  return xi;
}

Matrix6 adjoint(const Matrix3& r, const Vector3& p) {
  Matrix6 ad;
  ad.topLeftCorner<3, 3>() = r;
  ad.topRightCorner<3, 3>() = skew(p) * r;
  ad.bottomLeftCorner<3, 3>().setZero();
  ad.bottomRightCorner<3, 3>() = r;
  return ad;
}

Matrix3 rpyToRotation(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Matrix3 r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

Vector3 rotationToRpy(const Matrix3& r, double yawHint) {
  // The first column is (cy cp, sy cp, -sp): its direction in the xy plane is the yaw for
  // cp > 0, whatever its length, so this stays exact up to the singularity.
  const double cp = std::hypot(r(0, 0), r(1, 0));
  const double yaw = cp > kGimbalLock ? std::atan2(r(1, 0), r(0, 0)) : yawHint;
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double pitch = std::atan2(-r(2, 0), cp);
  // Rz(yaw)^T R = Ry(pitch) Rx(roll), whose second row (0, cos roll, -sin roll) does not vanish
  // with cos(pitch): roll stays exact even where yaw is ill-conditioned.
  const double roll = std::atan2(sy * r(0, 2) - cy * r(1, 2), cy * r(1, 1) - sy * r(0, 1));
  return {roll, pitch, yaw};
}

Vector4 rotationToQuaternion(const Matrix3& r) {
  const Eigen::Quaterniond q(r);
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  return sign * Vector4(q.w(), q.x(), q.y(), q.z());
}

Matrix3 quaternionToRotation(const Vector4& q) {
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
}

void integrateRpyPose(Eigen::Ref<Eigen::VectorXd> pose, const Vector6& twist, double dt) {
  if (twist.isZero(0.0)) return;
  const Matrix3 r = rpyToRotation(pose(3), pose(4), pose(5));
  const Pose step = expSE3(twist * dt);
  pose.head<3>() += r * step.translation();
  pose.segment<3>(3) = rotationToRpy(r * step.linear(), pose(5));
}

Pose rpyPose(const Eigen::Ref<const Eigen::VectorXd>& xyzrpy) {
  Pose m = Pose::Identity();
  m.translation() = xyzrpy.head<3>();
  m.linear() = rpyToRotation(xyzrpy(3), xyzrpy(4), xyzrpy(5));
  return m;
}

}  // namespace sot::robotics
