#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <memory>

#include "robot_model.hpp"

// One interface over the two implementations of a robot's kinematics and dynamics: the native
// engine (the control path: no allocation after construction) and the Simbody twin (the world's
// physics, for cross-checks). Both speak the conventions of docs/conventions.md: q and v of size
// nv, the base's velocity (linear, angular) in the base frame, Jacobian rows [linear; angular],
// URDF's gravity (0, 0, -9.81). Call setPosition first; every other query uses that configuration.

namespace sot::dynamics {

using Vector6d = Eigen::Matrix<double, 6, 1>;

/// Where a frame Jacobian's rows are expressed: in the frame itself (the Dynamic entity's op-point
/// Jacobians), or in world axes at the frame's origin.
enum class JacobianFrame { Local, WorldAligned };

class Engine {
 public:
  virtual ~Engine() = default;
  virtual const RobotModel& model() const = 0;

  /// The configuration every query below refers to (size nv, finite).
  virtual void setPosition(const Eigen::VectorXd& q) = 0;
  virtual Eigen::Isometry3d framePose(const Frame& frame) = 0;
  /// J (6 x nv) with [linear; angular] velocity of the frame = J v.
  virtual void frameJacobian(const Frame& frame, JacobianFrame reference,
                             Eigen::Ref<Eigen::MatrixXd> J) = 0;
  virtual Eigen::Vector3d centerOfMass() = 0;
  /// Jcom (3 x nv), world axes.
  virtual void comJacobian(Eigen::Ref<Eigen::MatrixXd> J) = 0;
  /// The joint-space inertia matrix M(q) (nv x nv).
  virtual void massMatrix(Eigen::Ref<Eigen::MatrixXd> M) = 0;
  /// tau = M(q) a + b(q, v), gravity included.
  virtual void inverseDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                               Eigen::Ref<Eigen::VectorXd> tau) = 0;
  /// a with M(q) a + b(q, v) = tau.
  virtual void forwardDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                               Eigen::Ref<Eigen::VectorXd> a) = 0;
  /// The centroidal momentum (linear; angular about the centre of mass), world axes.
  virtual Vector6d centroidalMomentum(const Eigen::VectorXd& v) = 0;
  /// The centroidal momentum matrix A (6 x nv): centroidalMomentum(v) = A v.
  virtual void centroidalMatrix(Eigen::Ref<Eigen::MatrixXd> A) = 0;
};

/// The native engine on `model` (kept alive by the engine).
std::unique_ptr<Engine> makeNativeEngine(std::shared_ptr<const RobotModel> model);

}  // namespace sot::dynamics
