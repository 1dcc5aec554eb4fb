#pragma once

#include <Eigen/Geometry>
#include <random>
#include <sot/value.hpp>
#include <vector>

// A random serial chain written for the tests, independent of the dynamics component: world
// poses of its links, their body Jacobians (6 x nv, rows [linear; angular], in the link's own
// frame, as the Dynamic entity's JNAME) and a centre of mass, with an optional free flyer that
// follows the conventions of docs/conventions.md (q = (x, y, z, roll, pitch, yaw, joints...), v
// with the base twist in the base frame).

namespace sot::features::test {

using Pose = Eigen::Isometry3d;
using Twist = Eigen::Matrix<double, 6, 1>;

Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw);
/// The inverse of rpyToRotation, for |pitch| < pi/2.
Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& r);
/// m moved by h along the body twist xi (to first order, which is all a central difference of
/// an even step sees).
Pose displaced(const Pose& m, const Twist& xi, double h);
/// Maps body twists of frame b onto frame a: xi_a = adjointOf(aMb) xi_b.
Eigen::Matrix<double, 6, 6> adjointOf(const Pose& amb);
/// The body twist taking `minus` through `mid` to `plus` in steps of h (central differences).
Twist bodyVelocity(const Pose& minus, const Pose& mid, const Pose& plus, double h);

struct Chain {
  bool floating = false;
  std::vector<Pose> offsets;  ///< joint i's frame in link i-1's (the base's for i = 0)
  std::vector<Eigen::Vector3d> axes;
  std::vector<bool> prismatic;

  int joints() const { return static_cast<int>(axes.size()); }
  int nv() const { return (floating ? 6 : 0) + joints(); }
  Pose base(const Vector& q) const;
  /// The world pose of link i (the base for i = -1).
  Pose link(const Vector& q, int i) const;
  /// The body Jacobian of link i.
  Matrix jacobian(const Vector& q, int i) const;
  /// The links' origins weighted by masses 1, 2, 3...
  Eigen::Vector3d com(const Vector& q) const;
  /// Its Jacobian (world axes).
  Matrix jcom(const Vector& q) const;
  /// q moved by h along coordinate k of v: the base along its body twist, a joint by h.
  Vector move(const Vector& q, int k, double h) const;
  Vector randomConfiguration(std::mt19937& rng) const;
};

/// Random offsets, random unit axes, a quarter of the joints prismatic.
Chain randomChain(std::mt19937& rng, int joints, bool floating);

/// (f(h) - f(-h)) / 2h.
template <class F>
Vector centralDifference(F&& f, double h) {
  return (f(h) - f(-h)) / (2.0 * h);
}

/// The largest entry of |a - b| over max(1, the largest entry of |b|).
inline double relativeError(const Matrix& a, const Matrix& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

}  // namespace sot::features::test
