#pragma once

#include <Eigen/Geometry>
#include <string>
#include <vector>

// The immutable model of a robot, read from URDF (the Pinocchio split: this is the Model; the
// algorithms keep their work buffers elsewhere). Conventions are the contract's (section 4):
// q = (x, y, z, roll, pitch, yaw, joints...) for a floating base, joints in depth-first
// pre-order from the root link, children visited by joint name (byte order), fixed joints
// merged into their parent body.

namespace sot::dynamics {

enum class JointType { FreeFlyer, Revolute, Continuous, Prismatic };
const char* jointTypeName(JointType type);

/// Mass, centre of mass and rotational inertia about the centre of mass, in the body frame.
struct Inertia {
  double mass = 0.0;
  Eigen::Vector3d com = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotational = Eigen::Matrix3d::Zero();

  /// This and `other` (expressed in the same frame) as one rigid body.
  Inertia merged(const Inertia& other) const;
  /// The same body seen from a frame where this one sits at `pose`.
  Inertia transformed(const Eigen::Isometry3d& pose) const;
};

/// One moving body: a URDF link and every link fixed to it.
struct Body {
  std::string name;  ///< the link that the joint moves
  int parent = -1;   ///< body index; -1 for the root
  int joint = -1;    ///< joint index; -1 for the root of a fixed-base robot
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();  ///< joint frame in the parent body
  Inertia inertia;
};

struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  int body = -1;                                    ///< the body it moves
  int q = 0;                                        ///< first coordinate in q (and in v: nq == nv)
  int nq = 1;                                       ///< 6 for the free flyer, else 1
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in the joint frame
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
  std::string mimics;  ///< the joint a URDF mimic tag names; treated as independent
};

/// Every URDF link and joint, as a fixed placement in a body.
struct Frame {
  enum class Kind { Link, Joint };
  std::string name;
  Kind kind = Kind::Link;
  int body = 0;
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
};

struct ModelOptions {
  bool floatingBase = false;
  /// A moving body with no mass and no inertia makes the mass matrix singular and is refused;
  /// a positive value gives such bodies this mass (kg) and a matching small inertia instead.
  double regularise = 0.0;
  /// Principal moments must satisfy c <= a + b. Some published models break it slightly (the
  /// TALOS gripper motors by 2.6 %): this relative excess of c over a + b is then accepted.
  double triangleTolerance = 0.0;
};

struct RobotModel {
  std::string name;
  bool floatingBase = false;
  int nq = 0;
  int nv = 0;
  std::vector<Body> bodies;   ///< parents before children
  std::vector<Joint> joints;  ///< in q order
  std::vector<Frame> frames;
  double totalMass = 0.0;
  Eigen::VectorXd lowerJl, upperJl, upperVl, upperTl;  ///< the contract's limit signals

  /// Movable joint names in q order (the free flyer excluded), as getJointNames returns them.
  std::vector<std::string> jointNames() const;
  /// Null when there is no such link or joint.
  const Frame* findFrame(const std::string& name) const;
};

/// Reads and validates a URDF. Throws sot::Error (InvalidArgument) listing every problem, each
/// naming the link or joint and the value at fault.
RobotModel loadUrdfFile(const std::string& path, const ModelOptions& options = {});
// The text of a URDF file; throws NotFound naming the path.
std::string readUrdfFile(const std::string& path);
RobotModel parseUrdf(const std::string& xml, const std::string& label,
                     const ModelOptions& options = {});

}  // namespace sot::dynamics
