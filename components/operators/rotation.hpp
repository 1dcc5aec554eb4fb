#pragma once

#include <Eigen/Core>

// Rotation parametrisations (contract section 4): roll-pitch-yaw with R = Rz(yaw) Ry(pitch)
// Rx(roll), unit quaternions written (qw, qx, qy, qz), and theta-u (angle times unit axis).
// Pure functions on fixed-size Eigen types: nothing allocates.

namespace sot::operators {

using Rotation = Eigen::Matrix3d;

/// R = Rz(yaw) Ry(pitch) Rx(roll), rpy = (roll, pitch, yaw).
Rotation rpyToRotation(const Eigen::Vector3d& rpy);
/// (roll, pitch, yaw) with pitch in [-pi/2, pi/2] and roll, yaw in [-pi, pi]. At the singularity
/// (|pitch| = pi/2) only roll - yaw (or roll + yaw) is defined: yaw comes from what is left of
/// the first column, and roll is solved from the yaw found, so that the angles give R back.
Eigen::Vector3d rotationToRpy(const Rotation& r);

/// (qw, qx, qy, qz) with qw >= 0.
Eigen::Vector4d rotationToQuaternion(const Rotation& r);
/// The rotation of q / |q|; q = (qw, qx, qy, qz) must not be zero.
Rotation quaternionToRotation(const Eigen::Vector4d& q);

/// theta * u with theta in [0, pi]. From the antisymmetric part of R below pi/2, from its
/// symmetric part above, where the former loses precision.
Eigen::Vector3d rotationToUTheta(const Rotation& r);
/// Rodrigues' formula, with Taylor coefficients near 0.
Rotation uThetaToRotation(const Eigen::Vector3d& u);

}  // namespace sot::operators
