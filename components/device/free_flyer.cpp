#include "free_flyer.hpp"

#include <cmath>
#include <limits>

namespace sot::device {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& a) {
  Eigen::Matrix3d s;
  s << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return s;
}

// Below this angle the closed forms lose digits to cancellation: use their Taylor series.
constexpr double kSmallAngle = 1e-2;
// Where cos(pitch) is rounding noise, yaw and roll cannot be told apart in the rotation. Any
// yaw then rebuilds the rotation to within 2 cos(pitch): only there is the hint used.
constexpr double kGimbalLock = std::numeric_limits<double>::epsilon();

}  // namespace

Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& R, double yawHint) {
  const double cp = std::hypot(R(0, 0), R(1, 0));
  const double pitch = std::atan2(-R(2, 0), cp);
  const double yaw = cp > kGimbalLock ? std::atan2(R(1, 0), R(0, 0)) : yawHint;
  // Rz(yaw)^T R = Ry(pitch) Rx(roll), whose second row (0, cos roll, -sin roll) does not
  // vanish with cos(pitch): roll stays exact even where yaw is ill-conditioned.
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const double m11 = cy * R(1, 1) - sy * R(0, 1);
  const double m12 = cy * R(1, 2) - sy * R(0, 2);
  return {std::atan2(-m12, m11), pitch, yaw};
}

void se3Exp(const Eigen::Vector3d& w, double dt, Eigen::Matrix3d& rotation, Eigen::Matrix3d& V) {
  const Eigen::Vector3d phi = w * dt;
  const double theta2 = phi.squaredNorm();
  const double theta = std::sqrt(theta2);
  double a, b, c;  // sin t / t, (1 - cos t) / t^2, (t - sin t) / t^3
  if (theta < kSmallAngle) {
    a = 1.0 - theta2 / 6.0 * (1.0 - theta2 / 20.0);
    b = 0.5 - theta2 / 24.0 * (1.0 - theta2 / 30.0);
    c = 1.0 / 6.0 - theta2 / 120.0 * (1.0 - theta2 / 42.0);
  } else {
    const double s = std::sin(theta);
    const double h = std::sin(0.5 * theta);
    a = s / theta;
    b = 2.0 * h * h / theta2;
    c = (theta - s) / (theta2 * theta);
  }
  const Eigen::Matrix3d k = skew(phi);
  const Eigen::Matrix3d k2 = k * k;
  rotation = Eigen::Matrix3d::Identity() + a * k + b * k2;
  V = Eigen::Matrix3d::Identity() + b * k + c * k2;
}

void integrateFreeFlyer(Eigen::Ref<Eigen::VectorXd> pose, const Eigen::Vector3d& v,
                        const Eigen::Vector3d& w, double dt) {
  if (v.isZero(0.0) && w.isZero(0.0)) return;  // at rest, q stays bit for bit
  const Eigen::Matrix3d R = rpyToRotation(pose[3], pose[4], pose[5]);
  Eigen::Matrix3d step, V;
  se3Exp(w, dt, step, V);
  pose.head<3>() += R * (V * (v * dt));
  pose.segment<3>(3) = rotationToRpy(R * step, pose[5]);
}

}  // namespace sot::device
