#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/tree.hpp>
#include <string>
#include <vector>

#include <robot_model.hpp>

// A KDL::Tree built from a sot::dynamics::RobotModel, for the dynamics benchmark only. Each
// body is one segment whose tip is the body's joint frame, its inertia the body's (about the
// centre of mass, in the body frame). A free flyer becomes a chain of three prismatic joints
// along the world axes and three revolute ones about z, y and x (R = Rz(yaw) Ry(pitch) Rx(roll)),
// the last carrying the base body. Requested frames are extra fixed segments on their bodies.
//
// KDL's coordinates are not ours (docs/conventions.md): the base's joints are rates of (x, y, z)
// and of the Euler angles, where v has the base's linear and angular velocity in the base frame.
// With qdot_kdl = T(q) v (T the identity but for the base's 6 x 6 block B), the conversions are J v
// = J_kdl T v, tau = T^T tau_kdl and M = T^T M_kdl T; the helpers below apply them. The
// accelerations differ too: qddot_kdl = T dv/dt + (dT/dt) v, so b(q, v) = RNEA(q, v, 0) is
// T^T RNEA_kdl(q, T v, (dT/dt) v).

namespace sot::bench {

struct KdlModel {
  /// The tree of `model`, with one extra fixed segment per frame in `frames`.
  KdlModel(const dynamics::RobotModel& model, const std::vector<const dynamics::Frame*>& frames);
  // `walk` points into `tree`, which KDL copies rather than moves: built in place only.
  KdlModel(const KdlModel&) = delete;
  KdlModel& operator=(const KdlModel&) = delete;

  KDL::Tree tree{"world"};
  unsigned nj = 0;                       ///< KDL's joint count (== model.nv)
  int baseQ = -1;                        ///< first coordinate of the free flyer, -1 without one
  std::vector<unsigned> kdlIndex;        ///< KDL joint number of each coordinate of q
  std::vector<std::string> bodySegment;  ///< the segment of each body
  /// Every segment carrying a joint or a body, parents first, and each one's parent in this
  /// list (-1 for the tree's root): the order of a forward-kinematics walk.
  std::vector<const KDL::TreeElement*> walk;
  std::vector<int> walkParent;
  std::vector<int> bodyWalk;  ///< index in `walk` of each body's segment
};

/// The segment name of a frame added with buildKdlModel.
std::string frameSegmentName(const dynamics::Frame& frame);

KDL::Frame toKdl(const Eigen::Isometry3d& pose);
Eigen::Isometry3d toEigen(const KDL::Frame& frame);

/// KDL's joint positions for q.
void toKdlPositions(const KdlModel& kdl, const Eigen::VectorXd& q, KDL::JntArray& out);

/// The base block B of T(q): (x, y, z) rates = R v_linear, (roll, pitch, yaw) rates = E^-1
/// omega, in the order of q (docs/conventions.md). Identity without a free flyer.
Eigen::Matrix<double, 6, 6> baseVelocityMap(const KdlModel& kdl, const Eigen::VectorXd& q);

/// KDL's joint velocities T(q) v.
void toKdlVelocities(const KdlModel& kdl, const Eigen::Matrix<double, 6, 6>& B,
                     const Eigen::VectorXd& v, KDL::JntArray& out);

/// KDL's joint accelerations (dT/dt) v, those of dv/dt = 0 in v: zero but for the
/// base's (x, y, z) and Euler angles.
void toKdlBiasAccelerations(const KdlModel& kdl, const Eigen::Matrix<double, 6, 6>& B,
                            const Eigen::VectorXd& q, const Eigen::VectorXd& v, KDL::JntArray& out);

/// The first `rows` rows of J_kdl T, in the column order of v, into J (rows x nv).
void fromKdlJacobian(const KdlModel& kdl, const Eigen::Matrix<double, 6, 6>& B,
                     const KDL::Jacobian& jac, int rows, Eigen::Ref<Eigen::MatrixXd> J);

/// T^T tau_kdl, in the order of v.
void fromKdlForces(const KdlModel& kdl, const Eigen::Matrix<double, 6, 6>& B,
                   const KDL::JntArray& tau, Eigen::Ref<Eigen::VectorXd> out);

/// T^T M_kdl T, in the order of v (M_kdl nj x nj, KDL's order).
void fromKdlMassMatrix(const KdlModel& kdl, const Eigen::Matrix<double, 6, 6>& B,
                       const Eigen::MatrixXd& Mkdl, Eigen::Ref<Eigen::MatrixXd> M);

}  // namespace sot::bench
