#pragma once

#include "kinematics.hpp"

// Dynamics from the bodies' Jacobians: M = sum_i (m_i Jv_i^T Jv_i + Jw_i^T I_i Jw_i), and the
// gravity torque from each body's weight. Straightforward rather than fast (O(n^3)): the
// reference that the recursive algorithms (CRBA, RNEA, ABA) are checked against.

namespace sot::dynamics {

/// Work buffers of the reference algorithms, sized once.
struct ReferenceData {
  explicit ReferenceData(const RobotModel& model) : J(6, model.nv) {}
  Eigen::MatrixXd J;  ///< one body's Jacobian at its centre of mass, world-aligned
};

/// The joint-space inertia matrix (nv x nv) at the configuration of the last forwardKinematics.
void massMatrixReference(const RobotModel& model, const KinematicsData& kin, ReferenceData& ref,
                         Eigen::Ref<Eigen::MatrixXd> M);

/// The generalized gravity force (nv), with gravity (0, 0, -g): the torque the joints must
/// supply to hold the robot still, as sot-dynamic's gravityTorque.
void gravityTorqueReference(const RobotModel& model, const KinematicsData& kin, ReferenceData& ref,
                            Eigen::Ref<Eigen::VectorXd> tau, double g = 9.81);

}  // namespace sot::dynamics
