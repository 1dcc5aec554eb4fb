#pragma once

#include <cmath>
#include <robotics/lie.hpp>
#include <variant>

// One small model per kind of joint, chosen once per body (as Pinocchio's joint models): how
// the body moves in its parent's frame, its motion subspace S (the body's twist [linear;
// angular], in its own frame, is S times its coordinates' velocities), and integration and
// difference of its coordinates. The algorithms visit the variant and never branch on a type.

namespace sot::robotics {

template <int N>
using Subspace = Eigen::Matrix<double, 6, N>;

/// The root of a fixed-base robot: welded to the world, no coordinate.
struct JointFixed {
  static constexpr int kNv = 0;
  void calc(const Pose& placement, const double* /*q*/, Pose& relative) const {
    relative = placement;
  }
  Subspace<0> subspace() const { return {}; }
  Vector6 motion(const double* /*v*/) const { return Vector6::Zero(); }
  Subspace<0> worldColumns(const Pose& /*body*/, const Vector3& /*point*/) const { return {}; }
  void integrate(double* /*q*/, const double* /*v*/, double /*dt*/) const {}
  void difference(const double* /*q0*/, const double* /*q1*/, double* /*v*/) const {}
};

/// What a joint of one coordinate along or about a unit axis shares: its subspace S (6 x 1,
/// computed once), S v, and coordinates that add.
struct OneAxisJoint {
  static constexpr int kNv = 1;

  OneAxisJoint(const Vector3& unitAxis, bool turns) : axis(unitAxis) {
    if (turns) {
      subspace_ << Vector3::Zero(), unitAxis;
    } else {
      subspace_ << unitAxis, Vector3::Zero();
    }
  }
  const Subspace<1>& subspace() const { return subspace_; }
  Vector6 motion(const double* v) const { return subspace_ * v[0]; }
  void integrate(double* q, const double* v, double dt) const { q[0] += v[0] * dt; }
  void difference(const double* q0, const double* q1, double* v) const { v[0] = q1[0] - q0[0]; }

  Vector3 axis;

 private:
  Subspace<1> subspace_;
};

/// Turns about a unit axis of the joint frame; q is the angle (rad): one sincos and a 3 x 3
/// product per calc.
struct JointRevolute : OneAxisJoint {
  JointRevolute() : JointRevolute(Vector3::UnitZ()) {}
  explicit JointRevolute(const Vector3& unitAxis) : OneAxisJoint(unitAxis, true) {}

  void calc(const Pose& placement, const double* q, Pose& relative) const {
    // Rodrigues with a unit axis: R = cos q I + sin q [a]x + (1 - cos q) a a^T.
    const double c = std::cos(q[0]), s = std::sin(q[0]);
    Matrix3 r = (1.0 - c) * (axis * axis.transpose()) + s * skew(axis);
    r.diagonal().array() += c;
    relative.translation() = placement.translation();
    relative.linear().noalias() = placement.linear() * r;
  }
  /// [linear velocity of `point`; angular velocity] in world axes, per unit of v.
  Subspace<1> worldColumns(const Pose& body, const Vector3& point) const {
    Subspace<1> c;
    c.tail<3>().noalias() = body.linear() * axis;
    c.head<3>() = c.tail<3>().cross(point - body.translation());
    return c;
  }
};

/// Slides along a unit axis of the joint frame; q is the displacement (m).
struct JointPrismatic : OneAxisJoint {
  JointPrismatic() : JointPrismatic(Vector3::UnitX()) {}
  explicit JointPrismatic(const Vector3& unitAxis) : OneAxisJoint(unitAxis, false) {}

  void calc(const Pose& placement, const double* q, Pose& relative) const {
    relative.linear() = placement.linear();
    relative.translation() = placement.translation() + placement.linear() * (axis * q[0]);
  }
  Subspace<1> worldColumns(const Pose& body, const Vector3& /*point*/) const {
    Subspace<1> c;
    c.head<3>().noalias() = body.linear() * axis;
    c.tail<3>().setZero();
    return c;
  }
};

/// The floating base: q = (x, y, z, roll, pitch, yaw) in the world, v = the body twist
/// [linear; angular] in the base frame, so that S is the identity.
struct JointFreeFlyer {
  static constexpr int kNv = 6;

  void calc(const Pose& /*placement*/, const double* q, Pose& relative) const {
    relative.translation() = Vector3(q[0], q[1], q[2]);
    relative.linear() = rpyToRotation(q[3], q[4], q[5]);
  }
  Subspace<6> subspace() const { return Subspace<6>::Identity(); }
  Vector6 motion(const double* v) const { return Eigen::Map<const Vector6>(v); }
  Subspace<6> worldColumns(const Pose& body, const Vector3& point) const {
    Subspace<6> c;
    c.topLeftCorner<3, 3>() = body.linear();
    c.topRightCorner<3, 3>().noalias() = -skew(point - body.translation()) * body.linear();
    c.bottomLeftCorner<3, 3>().setZero();
    c.bottomRightCorner<3, 3>() = body.linear();
    return c;
  }
  void integrate(double* q, const double* v, double dt) const {
    integrateRpyPose(Eigen::Map<Vector6>(q), Eigen::Map<const Vector6>(v), dt);
  }
  void difference(const double* q0, const double* q1, double* v) const {
    const Pose m0 = rpyPose(Eigen::Map<const Vector6>(q0));
    const Pose m1 = rpyPose(Eigen::Map<const Vector6>(q1));
    Eigen::Map<Vector6> out(v);
    out = logSE3(m0.inverse() * m1);
  }
};

using JointModel = std::variant<JointFixed, JointRevolute, JointPrismatic, JointFreeFlyer>;

/// Calls f with the joint model's alternative. A switch rather than std::visit, whose table of
/// function pointers GCC does not inline: the algorithms visit a joint per body and ancestor.
template <class F>
decltype(auto) visitJoint(const JointModel& j, F&& f) {
  switch (j.index()) {
    case 1:
      return f(*std::get_if<JointRevolute>(&j));
    case 2:
      return f(*std::get_if<JointPrismatic>(&j));
    case 3:
      return f(*std::get_if<JointFreeFlyer>(&j));
    default:
      return f(*std::get_if<JointFixed>(&j));
  }
}

/// The number of coordinates of a joint model.
inline int jointNv(const JointModel& j) {
  return std::visit([](const auto& m) { return m.kNv; }, j);
}

}  // namespace sot::robotics
