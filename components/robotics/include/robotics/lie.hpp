#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

// SO(3) and SE(3), with the conventions of docs/conventions.md: twists and Jacobian rows are
// [linear; angular]; the twist of a frame is its body twist (both parts in the frame's own
// axes), so that M(t + dt) = M(t) exp(xi dt); roll-pitch-yaw means R = Rz(yaw) Ry(pitch)
// Rx(roll); quaternions are written (w, x, y, z); theta-u is the angle times the unit axis.
// Pure functions on fixed-size types: nothing allocates.

namespace sot::robotics {

using Vector3 = Eigen::Vector3d;
using Vector4 = Eigen::Vector4d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;
using Pose = Eigen::Isometry3d;

/// The matrix of w x . (skew-symmetric).
Matrix3 skew(const Vector3& w);

/// Rodrigues' formula: the rotation of theta-u phi (series near 0).
Matrix3 expSO3(const Vector3& phi);
/// theta-u of a rotation, theta in [0, pi]. Through the quaternion, which stays well
/// conditioned near pi where the skew part of R vanishes.
Vector3 logSO3(const Matrix3& r);
/// SO(3)'s left Jacobian at phi: the V of the SE(3) exponential, exp(v, w) = (exp(w), V(w) v).
Matrix3 leftJacobianSO3(const Vector3& phi);
/// The inverse of SO(3)'s right Jacobian at phi: log(R exp(w)) = log(R) + Jr^-1(log R) w to
/// first order. Defined on [0, 2 pi), so finite at pi.
Matrix3 inverseRightJacobianSO3(const Vector3& phi);

/// The pose exp(xi) of the body twist xi = [v; w] held for a unit time.
Pose expSE3(const Vector6& xi);
/// The body twist xi with exp(xi) = m: [V(phi)^-1 p; phi], phi = log R.
Vector6 logSE3(const Pose& m);
/// Maps body twists of frame b onto frame a, for b at (r, p) in a: xi_a = adjoint xi_b.
Matrix6 adjoint(const Matrix3& r, const Vector3& p);

/// R = Rz(yaw) Ry(pitch) Rx(roll).
Matrix3 rpyToRotation(double roll, double pitch, double yaw);
inline Matrix3 rpyToRotation(const Vector3& rpy) { return rpyToRotation(rpy(0), rpy(1), rpy(2)); }
/// (roll, pitch, yaw) with roll, yaw in [-pi, pi] and pitch in [-pi/2, pi/2], giving r back. At
/// pitch = +-pi/2 only roll -+ yaw is defined: where cos(pitch) is rounding noise, yaw is
/// `yawHint` (a previous yaw keeps a state continuous) and roll takes the rest. Never NaN.
Vector3 rotationToRpy(const Matrix3& r, double yawHint = 0.0);

/// (w, x, y, z) with w >= 0.
Vector4 rotationToQuaternion(const Matrix3& r);
/// The rotation of q / |q|; q = (w, x, y, z) must not be zero.
Matrix3 quaternionToRotation(const Vector4& q);

/// Moves the pose (x, y, z, roll, pitch, yaw) by the body twist [v; w] held for dt (a free
/// flyer's q of docs/conventions.md). At rest the pose stays bit for bit.
void integrateRpyPose(Eigen::Ref<Eigen::VectorXd> pose, const Vector6& twist, double dt);
/// The pose of (x, y, z, roll, pitch, yaw).
Pose rpyPose(const Eigen::Ref<const Eigen::VectorXd>& xyzrpy);

}  // namespace sot::robotics
