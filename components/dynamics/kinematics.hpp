#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "robot_model.hpp"

// Forward kinematics, frame Jacobians and the centre of mass, with the conventions of
// docs/conventions.md: the base's roll-pitch-yaw in q, its linear and angular velocity in v
// expressed in the base frame, Jacobian rows [linear; angular]. Work buffers live in
// KinematicsData, sized once from the model; the functions allocate nothing.

namespace sot::dynamics {

struct KinematicsData {
  explicit KinematicsData(const RobotModel& model);
  std::vector<Eigen::Isometry3d> bodyPose;     ///< world pose of each body's joint frame
  std::vector<Eigen::Isometry3d> relative;     ///< the same in the parent body (world for the root)
  std::vector<double> subtreeMass;             ///< comJacobian's: mass of each body's subtree
  std::vector<Eigen::Vector3d> subtreeMoment;  ///< and its first moment, world axes
};

/// Poses of every body for configuration q (size model.nq).
void forwardKinematics(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q);

/// World pose of a frame, after forwardKinematics.
Eigen::Isometry3d framePose(const KinematicsData& data, const Frame& frame);

/// The 6 x nv Jacobian of a frame, rows [linear; angular] of the frame's origin, expressed in
/// the frame itself (as sot-dynamic's op-point Jacobians) or, with `local` false, in world
/// axes; after forwardKinematics. `J` must be 6 x nv.
void frameJacobian(const RobotModel& model, const KinematicsData& data, const Frame& frame,
                   Eigen::Ref<Eigen::MatrixXd> J, bool local = true);

/// Centre of mass of the moving bodies in the world (for a fixed base, the links welded to the
/// world are left out, as Pinocchio does), and its 3 x nv Jacobian (into `J`, 3 x nv).
Eigen::Vector3d centerOfMass(const RobotModel& model, const KinematicsData& data);
void comJacobian(const RobotModel& model, KinematicsData& data, Eigen::Ref<Eigen::MatrixXd> J);

/// One body's Jacobian at its centre of mass, rows [linear; angular] in world axes (6 x nv).
void bodyComJacobian(const RobotModel& model, const KinematicsData& data, BodyIndex body,
                     Eigen::Ref<Eigen::MatrixXd> J);

}  // namespace sot::dynamics
