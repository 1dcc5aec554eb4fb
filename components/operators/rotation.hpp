#pragma once

#include <robotics/lie.hpp>

// Rotation parametrisations (docs/conventions.md), from the robotics library: roll-pitch-yaw
// with R = Rz(yaw) Ry(pitch) Rx(roll), unit quaternions written (qw, qx, qy, qz), and theta-u
// (angle times unit axis). Pure functions on fixed-size Eigen types: nothing allocates.

namespace sot::operators {

using Rotation = Eigen::Matrix3d;

using robotics::quaternionToRotation;
using robotics::rotationToQuaternion;
using robotics::rotationToRpy;
using robotics::rpyToRotation;

/// theta * u with theta in [0, pi].
inline Eigen::Vector3d rotationToUTheta(const Rotation& r) { return robotics::logSO3(r); }
/// Rodrigues' formula.
inline Rotation uThetaToRotation(const Eigen::Vector3d& u) { return robotics::expSO3(u); }

}  // namespace sot::operators
