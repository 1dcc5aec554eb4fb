#pragma once

#include <Eigen/Core>

// The free flyer of the contract (section 4): q = (x, y, z, roll, pitch, yaw) with
// R = Rz(yaw) Ry(pitch) Rx(roll), and v = (linear, angular velocity), both in the base frame.

namespace sot::device {

Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw);

/// (roll, pitch, yaw) with roll, yaw in [-pi, pi] and pitch in [-pi/2, pi/2]. At pitch = +-pi/2
/// only roll -+ yaw is defined: yaw is then `yawHint` (the previous yaw keeps the state
/// continuous) and roll takes the rest. Never NaN for a rotation matrix.
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& R, double yawHint = 0.0);

/// The SE(3) exponential of the body twist (v dt, w dt): the rotation exp([w dt]) and the
/// left Jacobian V(w dt), so that the pose moves to (R exp([w dt]), p + R V (v dt)).
void se3Exp(const Eigen::Vector3d& w, double dt, Eigen::Matrix3d& rotation, Eigen::Matrix3d& V);

/// Moves the pose (x, y, z, roll, pitch, yaw) by the body twist (v, w) held for dt.
void integrateFreeFlyer(Eigen::Ref<Eigen::VectorXd> pose, const Eigen::Vector3d& v,
                        const Eigen::Vector3d& w, double dt);

}  // namespace sot::device
