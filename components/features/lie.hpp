#pragma once

#include <Eigen/Core>
#include <sot/value.hpp>

// Rotation and pose algebra shared by the features. Twists are [linear; angular], and the
// twist of a frame is its body twist (both parts in the frame's own axes), as in the op-point
// Jacobians of the Dynamic entity: M(t + dt) = M(t) exp(xi dt).

namespace sot::features {

using Vector2 = Eigen::Vector2d;
using Vector3 = Eigen::Vector3d;
using Vector6 = Eigen::Matrix<double, 6, 1>;
using Matrix3 = Eigen::Matrix3d;
using Matrix6 = Eigen::Matrix<double, 6, 6>;

Matrix3 skew(const Vector3& w);

/// theta-u of a rotation matrix, theta in [0, pi]. Through the quaternion, which stays well
/// conditioned near pi where the skew part of R vanishes.
Vector3 logSO3(const Matrix3& r);

/// The inverse of SO(3)'s right Jacobian at phi = theta-u: log(R exp(w)) = log(R) +
/// inverseRightJacobian(log R) w to first order. Defined on [0, 2 pi), so finite at pi.
Matrix3 inverseRightJacobian(const Vector3& phi);

/// Maps body twists of frame b onto frame a: xi_a = adjoint(aRb, a_p_b) xi_b.
Matrix6 adjoint(const Matrix3& r, const Vector3& p);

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
