#pragma once

#include <Eigen/Core>
#include <vector>

#include <robotics/spatial.hpp>

#include "kinematics.hpp"

// Featherstone's recursive algorithms on spatial vectors ([linear; angular], each body in its
// own frame, docs/conventions.md): inverse dynamics (RNEA), forward dynamics (ABA) and the
// joint-space inertia matrix (CRBA). Each body's joint model gives its motion subspace, so the
// free flyer (S = I: v's base part is the base's body twist) needs no special case. Buffers
// live in DynamicsData, sized once; nothing allocates.

namespace sot::dynamics {

namespace spatial = robotics::spatial;
using Vector6d = robotics::Vector6;
using Matrix6d = robotics::Matrix6;

struct DynamicsData {
  explicit DynamicsData(const RobotModel& model);
  KinematicsData kin;                            ///< poses; `relative` is each body's transform X
  std::vector<spatial::RigidInertia> inertia;    ///< each body's, in its frame
  std::vector<spatial::RigidInertia> physical;   ///< the same made physical (forward dynamics)
  std::vector<spatial::RigidInertia> composite;  ///< its subtree's (CRBA, centroidal matrix)
  std::vector<Vector6d> v, a, f;                 ///< body velocities, accelerations, forces
  std::vector<Matrix6d> X;                       ///< ABA's motion transforms as matrices
  std::vector<Matrix6d> articulated;             ///< ABA's articulated-body inertias
  std::vector<Matrix6d> U, Dinv;     ///< ABA's I^A S and (S^T I^A S)^-1 (leading blocks)
  std::vector<Vector6d> bias, c, u;  ///< ABA's bias forces, velocity-product terms, u
};

/// Body poses and transforms for configuration q (runs forwardKinematics).
void updateTransforms(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& q);

/// tau = M(q) a + b(q, v), gravity (0, 0, -g) included; after updateTransforms.
void rnea(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v,
          const Eigen::VectorXd& a, Eigen::Ref<Eigen::VectorXd> tau, double g = 9.81);

/// Forward dynamics: the accelerations a with M a + b(q, v) = tau (Featherstone's
/// articulated-body algorithm), with the bodies' physical inertias (a massless moving subtree
/// gets the model's regularising mass: Body::physical); after updateTransforms.
void aba(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v,
         const Eigen::VectorXd& tau, Eigen::Ref<Eigen::VectorXd> a, double g = 9.81);

/// The joint-space inertia matrix M(q) (nv x nv); after updateTransforms.
void crba(const RobotModel& model, DynamicsData& data, Eigen::Ref<Eigen::MatrixXd> M);

/// The centroidal momentum (linear; angular about the centre of mass, world axes), from the
/// bodies' velocities; after updateTransforms.
Vector6d centroidalMomentum(const RobotModel& model, DynamicsData& data, const Eigen::VectorXd& v);

/// The centroidal momentum matrix A (6 x nv, rows as centroidalMomentum's), from the composite
/// inertias; after updateTransforms.
void centroidalMatrix(const RobotModel& model, DynamicsData& data, Eigen::Ref<Eigen::MatrixXd> A);

}  // namespace sot::dynamics
