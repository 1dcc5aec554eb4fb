#pragma once

#include <cstddef>
#include <limits>
#include <robotics/joint_model.hpp>
#include <string>
#include <vector>

// The immutable model of a robot, read from URDF once (the Pinocchio split: this is the Model;
// the algorithms keep their work buffers elsewhere). Conventions: docs/conventions.md. q = (x,
// y, z, roll, pitch, yaw, joints...) for a floating base, joints in depth-first pre-order from
// the root link, children visited by joint name (byte order), fixed joints merged into their
// parent body.

namespace sot::robotics {

/// Index into RobotModel::bodies, RobotModel::joints.
using BodyIndex = std::size_t;
using JointIndex = std::size_t;
/// No such body or joint: the root's parent, the joint of a fixed-base root.
inline constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();

enum class JointType { FreeFlyer, Revolute, Continuous, Prismatic };
const char* jointTypeName(JointType type);

/// Mass, centre of mass and rotational inertia about the centre of mass, in the body frame.
struct Inertia {
  double mass = 0.0;
  Vector3 com = Vector3::Zero();
  Matrix3 rotational = Matrix3::Zero();

  /// This and `other` (expressed in the same frame) as one rigid body.
  Inertia merged(const Inertia& other) const;
  /// The same body seen from a frame where this one sits at `pose`.
  Inertia transformed(const Pose& pose) const;
};

/// One moving body: a URDF link and every link fixed to it.
struct Body {
  std::string name;                   ///< the link that the joint moves
  BodyIndex parent = kNone;           ///< kNone for the root
  JointIndex joint = kNone;           ///< kNone for the root of a fixed-base robot
  JointModel motion = JointFixed{};   ///< how it moves in its parent
  Eigen::Index idx = 0;               ///< its first coordinate in q and v
  Pose placement = Pose::Identity();  ///< joint frame in the parent body
  Inertia inertia;                    ///< as the URDF gives it
  /// Where an engine needs physical values (forward dynamics, a simulation): the inertia made
  /// physical (the triangle inequality restored, a small mass on a massless moving subtree).
  Inertia physical;
  int nv() const { return jointNv(motion); }
};

struct Joint {
  std::string name;
  JointType type = JointType::Revolute;
  BodyIndex body = kNone;           ///< the body it moves
  Eigen::Index q = 0;               ///< first coordinate in q (and in v: nq == nv)
  int nq = 1;                       ///< 6 for the free flyer, else 1
  Vector3 axis = Vector3::UnitZ();  ///< unit, in the joint frame
  double lower = 0.0;
  double upper = 0.0;
  double velocity = 0.0;
  double effort = 0.0;
  double damping = 0.0;   ///< URDF <dynamics damping>, N m s/rad (N s/m)
  double friction = 0.0;  ///< URDF <dynamics friction>, N m (N)
  std::string mimics;     ///< the joint a URDF mimic tag names; treated as independent
};

/// Every URDF link and joint, as a fixed placement in a body.
struct Frame {
  enum class Kind { Link, Joint };
  std::string name;
  Kind kind = Kind::Link;
  BodyIndex body = 0;
  Pose placement = Pose::Identity();
  Inertia inertia;  ///< a link's own, in its frame, as the URDF gives it (merged into the body)
};

struct ModelOptions {
  bool floatingBase = false;
  /// Refuse, instead of loading with a warning, inertias that break the triangle inequality and
  /// moving subtrees without mass. Negative or non-finite numbers are always refused.
  bool strict = false;
  /// The mass (kg) that `Body::physical` gives a massless moving body.
  double regularisingMass = 1e-3;
};

struct RobotModel {
  std::string name;
  bool floatingBase = false;
  int nq = 0;
  int nv = 0;
  std::vector<Body> bodies;   ///< parents before children
  std::vector<Joint> joints;  ///< in q order
  std::vector<Frame> frames;
  double totalMass = 0.0;  ///< every link's
  /// The mass that the centre of mass counts: the moving bodies' (for a fixed base, the links
  /// welded to the world are left out, as Pinocchio does).
  double movingMass = 0.0;
  /// What was loaded although not physical, one line per link: "link \"L\": ...".
  std::vector<std::string> warnings;
  Eigen::VectorXd lowerJl, upperJl, upperVl, upperTl;  ///< the Dynamic entity's limit signals

  /// Movable joint names in q order (the free flyer excluded), as getJointNames returns them.
  std::vector<std::string> jointNames() const;
  /// Null when there is no such link or joint.
  const Frame* findFrame(const std::string& name) const;
  /// Whether body b counts in the centre of mass (not welded to the world).
  bool moves(BodyIndex b) const { return floatingBase || b != 0; }
};

/// Reads and validates a URDF. Throws sot::Error (InvalidArgument) listing every problem, each
/// naming the link or joint and the value at fault.
RobotModel loadUrdfFile(const std::string& path, const ModelOptions& options = {});
/// The text of a URDF file; throws NotFound naming the path.
std::string readUrdfFile(const std::string& path);
RobotModel parseUrdf(const std::string& xml, const std::string& label,
                     const ModelOptions& options = {});

/// The inertia with its principal moments raised, where needed, to satisfy the triangle
/// inequality c <= a + b (the smaller moments share the excess), and "" or what was changed.
Inertia physicalInertia(const Inertia& in, std::string* change = nullptr);

/// The same robot with every inertia made physical (Body::physical, each link's inertia through
/// physicalInertia) and its masses summed again: the robot a simulation sees.
RobotModel physicalModel(const RobotModel& model);

}  // namespace sot::robotics
