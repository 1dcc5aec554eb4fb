#pragma once

#include <Eigen/Core>
#include <robotics/lie.hpp>
#include <sot/value.hpp>

// The pose error shared by the features, on the robotics library's SO(3) and SE(3)
// (docs/conventions.md): twists [linear; angular], the twist of a frame its body twist, as in
// the op-point Jacobians of the Dynamic entity: M(t + dt) = M(t) exp(xi dt).

namespace sot::features {

using Vector2 = Eigen::Vector2d;
using robotics::Matrix3;
using robotics::Matrix6;
using robotics::Vector3;
using robotics::Vector6;

using robotics::adjoint;
using robotics::logSO3;
using robotics::skew;
inline Matrix3 inverseRightJacobian(const Vector3& phi) {
  return robotics::inverseRightJacobianSO3(phi);
}

/// The error of a current pose M = (R, p) against a desired pose D = (Rd, pd), in the current
/// frame: e = (R^T (p - pd), log(Rd^T R)). The rotation part is the same vector in both frames
/// (Rd^T R leaves its axis unchanged).
struct PoseError {
  Vector6 error;
  /// de = dCurrent xi_M for a body twist xi_M of the current frame.
  Matrix6 dCurrent;
  /// de = dDesired xi_D for a body twist xi_D of the desired frame.
  Matrix6 dDesired;
};

/// The error only, or the error and both derivatives.
void poseError(const Homogeneous& current, const Homogeneous& desired, PoseError& out,
               bool derivatives);

}  // namespace sot::features
