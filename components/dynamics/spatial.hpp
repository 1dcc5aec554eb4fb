#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "kinematics.hpp"

// Spatial algebra on 3-vector blocks (Featherstone's notation, each quantity in a body's own
// frame): motions are [angular; linear], forces [moment; force]. A body sits at `pose` (R, p) in
// its parent; transforms apply R and p directly instead of building 6 x 6 matrices, which is
// what keeps the recursive algorithms at a few hundred flops per body.

namespace sot::dynamics::spatial {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// A motion given in the parent's frame, in the frame of a body at `pose` (X m).
inline Vector6d motionToChild(const Eigen::Isometry3d& pose, const Vector6d& m) {
  Vector6d out;
  const auto rt = pose.linear().transpose();
  out.head<3>().noalias() = rt * m.head<3>();
  out.tail<3>().noalias() = rt * (m.tail<3>() - pose.translation().cross(m.head<3>()));
  return out;
}

/// A force given in the frame of a body at `pose`, in the parent's frame (X^T f).
inline Vector6d forceToParent(const Eigen::Isometry3d& pose, const Vector6d& f) {
  Vector6d out;
  out.tail<3>().noalias() = pose.linear() * f.tail<3>();
  out.head<3>().noalias() = pose.linear() * f.head<3>();
  out.head<3>() += pose.translation().cross(out.tail<3>());
  return out;
}

/// v x m, the derivative of motion m in a frame moving with velocity v.
inline Vector6d crossMotion(const Vector6d& v, const Vector6d& m) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(m.head<3>());
  out.tail<3>() = v.head<3>().cross(m.tail<3>()) + v.tail<3>().cross(m.head<3>());
  return out;
}

/// v x* f, the same for a force.
inline Vector6d crossForce(const Vector6d& v, const Vector6d& f) {
  Vector6d out;
  out.head<3>() = v.head<3>().cross(f.head<3>()) + v.tail<3>().cross(f.tail<3>());
  out.tail<3>() = v.head<3>().cross(f.tail<3>());
  return out;
}

/// A rigid body's inertia about its frame's origin: mass, first moment h = m c and rotational
/// inertia about the origin.
struct RigidInertia {
  double mass = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();

  static RigidInertia fromInertia(const Inertia& in) {
    const Eigen::Matrix3d c = crossMatrix(in.com);
    return {in.mass, in.mass * in.com, in.rotational - in.mass * c * c};
  }

  /// The momentum (or force) I v.
  Vector6d operator*(const Vector6d& v) const {
    Vector6d out;
    out.head<3>().noalias() = I * v.head<3>();
    out.head<3>() += h.cross(v.tail<3>());
    out.tail<3>() = mass * v.tail<3>() - h.cross(v.head<3>());
    return out;
  }

  RigidInertia& operator+=(const RigidInertia& o) {
    mass += o.mass;
    h += o.h;
    I += o.I;
    return *this;
  }

  /// The same body in the frame of the parent, for a body at `pose` in it (X^T I X).
  RigidInertia toParent(const Eigen::Isometry3d& pose) const {
    const Eigen::Matrix3d& r = pose.linear();
    const Eigen::Vector3d hr = r * h;
    const Eigen::Matrix3d px = crossMatrix(pose.translation());
    const Eigen::Matrix3d hx = crossMatrix(hr);
    RigidInertia out;
    out.mass = mass;
    out.h = hr + mass * pose.translation();
    out.I.noalias() = r * I * r.transpose();
    out.I -= px * hx + hx * px + mass * px * px;
    return out;
  }

  Matrix6d matrix() const {
    Matrix6d m;
    const Eigen::Matrix3d hx = crossMatrix(h);
    m.topLeftCorner<3, 3>() = I;
    m.topRightCorner<3, 3>() = hx;
    m.bottomLeftCorner<3, 3>() = hx.transpose();
    m.bottomRightCorner<3, 3>() = mass * Eigen::Matrix3d::Identity();
    return m;
  }
};

/// The 6 x 6 motion transform X of a body at `pose` (for the articulated-body inertias).
inline Matrix6d motionMatrix(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d rt = pose.linear().transpose();
  Matrix6d x = Matrix6d::Zero();
  x.topLeftCorner<3, 3>() = rt;
  x.bottomRightCorner<3, 3>() = rt;
  x.bottomLeftCorner<3, 3>() = -rt * crossMatrix(pose.translation());
  return x;
}

}  // namespace sot::dynamics::spatial
