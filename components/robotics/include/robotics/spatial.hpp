#pragma once

#include <robotics/lie.hpp>

// Spatial algebra on 3-vector blocks, in the order of docs/conventions.md: motions are
// [linear; angular] (the linear velocity of the frame's origin, then the angular velocity),
// forces [force; moment] (the moment about the frame's origin), each in a body's own axes. A
// body sits at `pose` (R, p) in its parent; transforms apply R and p directly instead of
// building 6 x 6 matrices, which keeps the recursive algorithms at a few hundred flops a body.

namespace sot::robotics::spatial {

/// A motion given in the parent's frame, in the frame of a body at `pose` (X m).
inline Vector6 motionToChild(const Pose& pose, const Vector6& m) {
  Vector6 out;
  const auto rt = pose.linear().transpose();
  out.tail<3>().noalias() = rt * m.tail<3>();
  out.head<3>().noalias() = rt * (m.head<3>() - pose.translation().cross(m.tail<3>()));
  return out;
}

/// A force given in the frame of a body at `pose`, in the parent's frame (X^T f).
inline Vector6 forceToParent(const Pose& pose, const Vector6& f) {
  Vector6 out;
  out.head<3>().noalias() = pose.linear() * f.head<3>();
  out.tail<3>().noalias() = pose.linear() * f.tail<3>();
  out.tail<3>() += pose.translation().cross(out.head<3>());
  return out;
}

/// v x m, the derivative of motion m in a frame moving with velocity v.
inline Vector6 crossMotion(const Vector6& v, const Vector6& m) {
  Vector6 out;
  out.head<3>() = v.tail<3>().cross(m.head<3>()) + v.head<3>().cross(m.tail<3>());
  out.tail<3>() = v.tail<3>().cross(m.tail<3>());
  return out;
}

/// v x* f, the same for a force.
inline Vector6 crossForce(const Vector6& v, const Vector6& f) {
  Vector6 out;
  out.head<3>() = v.tail<3>().cross(f.head<3>());
  out.tail<3>() = v.tail<3>().cross(f.tail<3>()) + v.head<3>().cross(f.head<3>());
  return out;
}

/// The 6 x 6 motion transform X of a body at `pose` (for the articulated-body inertias).
inline Matrix6 motionMatrix(const Pose& pose) {
  const Matrix3 rt = pose.linear().transpose();
  Matrix6 x;
  x.topLeftCorner<3, 3>() = rt;
  x.topRightCorner<3, 3>() = -rt * skew(pose.translation());
  x.bottomLeftCorner<3, 3>().setZero();
  x.bottomRightCorner<3, 3>() = rt;
  return x;
}

/// A rigid body's inertia about its frame's origin: mass, first moment h = m c and rotational
/// inertia about the origin.
struct RigidInertia {
  double mass = 0.0;
  Vector3 h = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();

  /// From the mass, the centre of mass and the rotational inertia about the centre of mass.
  static RigidInertia fromCentral(double mass, const Vector3& com, const Matrix3& central) {
    const Matrix3 c = skew(com);
    return {mass, mass * com, central - mass * c * c};
  }

  /// The momentum (or force) I v.
  Vector6 operator*(const Vector6& v) const {
    Vector6 out;
    out.head<3>() = mass * v.head<3>() - h.cross(v.tail<3>());
    out.tail<3>().noalias() = I * v.tail<3>();
    out.tail<3>() += h.cross(v.head<3>());
    return out;
  }

  RigidInertia& operator+=(const RigidInertia& o) {
    mass += o.mass;
    h += o.h;
    I += o.I;
    return *this;
  }

  /// The same body in the frame of the parent, for a body at `pose` in it (X^T I X).
  RigidInertia toParent(const Pose& pose) const {
    const Matrix3& r = pose.linear();
    const Vector3 hr = r * h;
    const Matrix3 px = skew(pose.translation());
    const Matrix3 hx = skew(hr);
    RigidInertia out;
    out.mass = mass;
    out.h = hr + mass * pose.translation();
    out.I.noalias() = r * I * r.transpose();
    out.I -= px * hx + hx * px + mass * px * px;
    return out;
  }

  Matrix6 matrix() const {
    Matrix6 m;
    const Matrix3 hx = skew(h);
    m.topLeftCorner<3, 3>() = mass * Matrix3::Identity();
    m.topRightCorner<3, 3>() = hx.transpose();
    m.bottomLeftCorner<3, 3>() = hx;
    m.bottomRightCorner<3, 3>() = I;
    return m;
  }
};

}  // namespace sot::robotics::spatial
