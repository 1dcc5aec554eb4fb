#include "rotation.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace sot::operators {

namespace {

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d k;
  k << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return k;
}

}  // namespace

Rotation rpyToRotation(const Eigen::Vector3d& rpy) {
  const double cr = std::cos(rpy(0)), sr = std::sin(rpy(0));
  const double cp = std::cos(rpy(1)), sp = std::sin(rpy(1));
  const double cy = std::cos(rpy(2)), sy = std::sin(rpy(2));
  Rotation r;
  r << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return r;
}

Eigen::Vector3d rotationToRpy(const Rotation& r) {
  // The first column is (cy cp, sy cp, -sp): its direction in the xy plane is the yaw (for
  // cp > 0), whatever its length, so this stays exact up to the singularity.
  const double yaw = std::atan2(r(1, 0), r(0, 0));
  const double c = std::cos(yaw), s = std::sin(yaw);
  const double pitch = std::atan2(-r(2, 0), c * r(0, 0) + s * r(1, 0));
  // Rz(yaw)^T R = Ry(pitch) Rx(roll), whose second row is (0, cr, -sr) whatever the pitch.
  const double roll = std::atan2(s * r(0, 2) - c * r(1, 2), c * r(1, 1) - s * r(0, 1));
  return {roll, pitch, yaw};
}

Eigen::Vector4d rotationToQuaternion(const Rotation& r) {
  const Eigen::Quaterniond q(r);
  const double sign = q.w() < 0 ? -1.0 : 1.0;
  return sign * Eigen::Vector4d(q.w(), q.x(), q.y(), q.z());
}

Rotation quaternionToRotation(const Eigen::Vector4d& q) {
  return Eigen::Quaterniond(q(0), q(1), q(2), q(3)).normalized().toRotationMatrix();
}

Eigen::Vector3d rotationToUTheta(const Rotation& r) {
  // w = sin(theta) u, c = cos(theta).
  const Eigen::Vector3d w(0.5 * (r(2, 1) - r(1, 2)), 0.5 * (r(0, 2) - r(2, 0)),
                          0.5 * (r(1, 0) - r(0, 1)));
  const double s = w.norm();
  const double c = std::clamp(0.5 * (r.trace() - 1.0), -1.0, 1.0);
  const double theta = std::atan2(s, c);
  if (c >= 0.0) return s > 0.0 ? Eigen::Vector3d(w * (theta / s)) : w;
  // (R + R^T) / 2 - c I = (1 - c) u u^T: the column of its largest diagonal term is the
  // best-conditioned multiple of u, and w gives the sign (both are right at theta = pi).
  const Eigen::Matrix3d b = 0.5 * (r + r.transpose()) - c * Eigen::Matrix3d::Identity();
  Eigen::Index k = 0;
  b.diagonal().maxCoeff(&k);
  Eigen::Vector3d u = b.col(k).normalized();
  if (u.dot(w) < 0.0) u = -u;
  return theta * u;
}

Rotation uThetaToRotation(const Eigen::Vector3d& u) {
  const double theta = u.norm();
  double a = 1.0 - theta * theta / 6.0;   // sin(theta) / theta
  double b = 0.5 - theta * theta / 24.0;  // (1 - cos(theta)) / theta^2
  if (theta > 1e-6) {
    const double h = std::sin(0.5 * theta) / theta;
    a = std::sin(theta) / theta;
    b = 2.0 * h * h;  // no cancellation, unlike 1 - cos
  }
  const Eigen::Matrix3d k = skew(u);
  return Eigen::Matrix3d::Identity() + a * k + b * k * k;
}

}  // namespace sot::operators
