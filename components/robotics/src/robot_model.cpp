#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <regex>
#include <robotics/format.hpp>
#include <robotics/robot_model.hpp>
#include <sot/error.hpp>
#include <sstream>

namespace sot::robotics {

namespace {

constexpr double kMax = std::numeric_limits<double>::max();

std::string num(double v) { return formatNumber(v); }

Pose toEigen(const urdf::Pose& p) {
  Pose t = Pose::Identity();
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z)
                   .normalized()
                   .toRotationMatrix();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  return t;
}

bool finite(const urdf::Pose& p) {
  return std::isfinite(p.position.x) && std::isfinite(p.position.y) &&
         std::isfinite(p.position.z) && std::isfinite(p.rotation.x) &&
         std::isfinite(p.rotation.y) && std::isfinite(p.rotation.z) && std::isfinite(p.rotation.w);
}

/// urdfdom accepts physically meaningless values (see the dependency notes): check them here.
class Checker {
 public:
  explicit Checker(const ModelOptions& o) : options_(o) {}

  void link(const urdf::Link& l) {
    const urdf::InertialSharedPtr& in = l.inertial;
    if (!in) return;
    const std::string who = "link \"" + l.name + "\": ";
    if (!std::isfinite(in->mass) || in->mass < 0) {
      issue(who + "mass must be finite and >= 0, got " + num(in->mass));
    }
    if (!finite(in->origin)) issue(who + "inertial origin is not finite");
    Eigen::Matrix3d i;
    i << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
    if (!i.allFinite()) {
      issue(who + "inertia has a non-finite entry");
      return;
    }
    const Eigen::Vector3d m = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(i).eigenvalues();
    const double tol = 1e-9 * std::max(1.0, m.cwiseAbs().maxCoeff());
    const std::string moments =
        " (principal moments " + num(m(0)) + ", " + num(m(1)) + ", " + num(m(2)) + ")";
    if (m(0) < -tol) {
      issue(who + "inertia is not positive semi-definite" + moments);
    } else if (m(2) > m(0) + m(1) + tol) {
      // Published models break it (TALOS, Romeo, iCub...): loaded with a warning unless strict.
      warn(who + "inertia breaks the triangle inequality" + moments +
           "; an engine that needs physical inertias raises the smaller moments");
    }
  }

  void joint(const urdf::Joint& j) {
    const std::string who = "joint \"" + j.name + "\": ";
    if (j.type == urdf::Joint::PLANAR || j.type == urdf::Joint::FLOATING) {
      issue(who + "type " + (j.type == urdf::Joint::PLANAR ? "planar" : "floating") +
            " is not supported (use floating_base for the root)");
    }
    if (!finite(j.parent_to_joint_origin_transform)) issue(who + "origin is not finite");
    const bool moving = j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS ||
                        j.type == urdf::Joint::PRISMATIC;
    const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
    if (moving && (!axis.allFinite() || axis.norm() < 1e-12)) {
      issue(who + "axis must be a finite, non-zero vector, got (" + num(axis.x()) + ", " +
            num(axis.y()) + ", " + num(axis.z()) + ")");
    }
    if (moving && j.limits) limits(j, who);
  }

  void issue(std::string text) { issues_.push_back(std::move(text)); }
  /// What loads with a warning, and is refused under `strict`.
  void warn(std::string text) {
    (options_.strict ? issues_ : warnings_)
        .push_back(std::move(text) + (options_.strict ? " (strict)" : ""));
  }
  const std::vector<std::string>& issues() const { return issues_; }
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  void limits(const urdf::Joint& j, const std::string& who) {
    const urdf::JointLimits& l = *j.limits;
    for (const auto& [name, v] : {std::pair{"lower", l.lower},
                                  {"upper", l.upper},
                                  {"velocity", l.velocity},
                                  {"effort", l.effort}}) {
      if (!std::isfinite(v)) issue(who + name + " limit is not finite");
    }
    if (j.type != urdf::Joint::CONTINUOUS && l.lower > l.upper) {
      issue(who + "lower limit " + num(l.lower) + " is above upper limit " + num(l.upper));
    }
    if (l.velocity < 0) issue(who + "velocity limit must be >= 0, got " + num(l.velocity));
    if (l.effort < 0) issue(who + "effort limit must be >= 0, got " + num(l.effort));
  }

  const ModelOptions& options_;
  std::vector<std::string> issues_;
  std::vector<std::string> warnings_;
};

Inertia inertiaOf(const urdf::Link& l) {
  Inertia out;
  if (!l.inertial) return out;
  const urdf::Inertial& in = *l.inertial;
  const Pose frame = toEigen(in.origin);
  Eigen::Matrix3d i;
  i << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  out.mass = in.mass;
  out.com = frame.translation();
  out.rotational = frame.linear() * i * frame.linear().transpose();
  return out;
}

/// Builds bodies, joints and frames by a depth-first pre-order walk, children by joint name.
class Builder {
 public:
  Builder(RobotModel& m, const ModelOptions& o) : m_(m), options_(o) {}

  void root(const urdf::Link& link) {
    Body b;
    b.name = link.name;
    if (options_.floatingBase) {
      Joint j;
      j.name = "root_joint";
      j.type = JointType::FreeFlyer;
      j.nq = 6;
      j.body = 0;
      j.lower = -kMax;
      j.upper = kMax;
      j.velocity = kMax;
      b.joint = 0;
      b.motion = JointFreeFlyer{};
      m_.joints.push_back(j);
      m_.nq = 6;
    }
    m_.bodies.push_back(b);
    visit(link, 0, Pose::Identity());
  }

 private:
  void visit(const urdf::Link& link, BodyIndex body, const Pose& inBody) {
    const Inertia own = inertiaOf(link);
    m_.frames.push_back({link.name, Frame::Kind::Link, body, inBody, own});
    m_.bodies[body].inertia = m_.bodies[body].inertia.merged(own.transformed(inBody));
    std::vector<urdf::JointSharedPtr> children = link.child_joints;
    std::sort(children.begin(), children.end(),
              [](const auto& a, const auto& b) { return a->name < b->name; });
    for (const auto& j : children) child(*j, link, body, inBody);
  }

  void child(const urdf::Joint& j, const urdf::Link& link, BodyIndex body, const Pose& inBody) {
    urdf::LinkConstSharedPtr next;
    for (const auto& c : link.child_links) {
      if (c->name == j.child_link_name) next = c;
    }
    if (!next) return;
    const Pose origin = inBody * toEigen(j.parent_to_joint_origin_transform);
    if (j.type == urdf::Joint::FIXED || j.type == urdf::Joint::PLANAR ||
        j.type == urdf::Joint::FLOATING) {
      m_.frames.push_back({j.name, Frame::Kind::Joint, body, origin, {}});
      visit(*next, body, origin);
      return;
    }
    Body b;
    b.name = next->name;
    b.parent = body;
    b.placement = origin;
    b.joint = m_.joints.size();
    const BodyIndex index = m_.bodies.size();
    m_.joints.push_back(movingJoint(j, index));
    const Joint& joint = m_.joints.back();
    b.idx = joint.q;
    if (joint.type == JointType::Prismatic) {
      b.motion = JointPrismatic{joint.axis};
    } else {
      b.motion = JointRevolute{joint.axis};
    }
    m_.bodies.push_back(b);
    m_.frames.push_back({j.name, Frame::Kind::Joint, index, Pose::Identity(), {}});
    visit(*next, index, Pose::Identity());
  }

  Joint movingJoint(const urdf::Joint& u, BodyIndex body) {
    Joint j;
    j.name = u.name;
    j.body = body;
    j.q = m_.nq++;
    j.type = u.type == urdf::Joint::PRISMATIC    ? JointType::Prismatic
             : u.type == urdf::Joint::CONTINUOUS ? JointType::Continuous
                                                 : JointType::Revolute;
    const Eigen::Vector3d axis(u.axis.x, u.axis.y, u.axis.z);
    j.axis = axis.norm() > 0 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitZ();
    const bool bounded = j.type != JointType::Continuous && u.limits;
    j.lower = bounded ? u.limits->lower : -kMax;
    j.upper = bounded ? u.limits->upper : kMax;
    j.velocity = u.limits ? u.limits->velocity : kMax;
    j.effort = u.limits ? u.limits->effort : kMax;
    if (u.mimic) j.mimics = u.mimic->joint_name;
    if (u.dynamics) {
      j.damping = u.dynamics->damping;
      j.friction = u.dynamics->friction;
    }
    return j;
  }

  RobotModel& m_;
  const ModelOptions& options_;
};

/// A joint that moves only bodies with neither mass nor inertia makes the mass matrix singular.
/// A joint that moves only bodies with neither mass nor inertia makes the mass matrix singular:
/// loaded with a warning (refused under `strict`); `physical` gives such bodies a small mass.
void checkMassless(RobotModel& m, const ModelOptions& options, Checker& check) {
  std::vector<Inertia> subtree(m.bodies.size());
  for (std::size_t i = m.bodies.size(); i-- > 0;) {
    subtree[i] = subtree[i].merged(m.bodies[i].inertia);
    const BodyIndex p = m.bodies[i].parent;
    if (p != kNone) subtree[p] = subtree[p].merged(subtree[i].transformed(m.bodies[i].placement));
  }
  for (std::size_t i = 0; i < m.bodies.size(); ++i) {
    Body& b = m.bodies[i];
    std::string change;
    b.physical = physicalInertia(b.inertia, &change);
    if (b.joint == kNone || subtree[i].mass > 0) continue;
    // Without mass, a sliding joint moves nothing; a turning one may still turn an inertia.
    const Joint& j = m.joints[b.joint];
    if (j.type != JointType::Prismatic && subtree[i].rotational.norm() > 0) continue;
    const double mass = options.regularisingMass;
    b.physical.mass = mass;
    b.physical.rotational = Matrix3::Identity() * mass * 1e-4;
    check.warn("link \"" + b.name + "\": it and every link it carries have no mass and no " +
               "inertia, so joint \"" + j.name + "\" makes the mass matrix singular; " +
               "forward dynamics and simulation give it " + num(mass) + " kg");
  }
}

void fillLimits(RobotModel& m) {
  m.nv = m.nq;
  m.lowerJl.resize(m.nq);
  m.upperJl.resize(m.nq);
  m.upperVl.resize(m.nq);
  m.upperTl.resize(m.nq);
  for (const Joint& j : m.joints) {
    // Free-flyer coordinates are unbounded and unactuated.
    const double effort = j.type == JointType::FreeFlyer ? 0.0 : j.effort;
    m.lowerJl.segment(j.q, j.nq).setConstant(j.lower);
    m.upperJl.segment(j.q, j.nq).setConstant(j.upper);
    m.upperVl.segment(j.q, j.nq).setConstant(j.velocity);
    m.upperTl.segment(j.q, j.nq).setConstant(effort);
  }
  m.totalMass = 0;
  m.movingMass = 0;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    m.totalMass += m.bodies[b].inertia.mass;
    if (m.moves(b)) m.movingMass += m.bodies[b].inertia.mass;
  }
}

}  // namespace

const char* jointTypeName(JointType type) {
  switch (type) {
    case JointType::FreeFlyer:
      return "free flyer";
    case JointType::Revolute:
      return "revolute";
    case JointType::Continuous:
      return "continuous";
    case JointType::Prismatic:
      return "prismatic";
  }
  return "?";
}

Inertia Inertia::merged(const Inertia& o) const {
  const double total = mass + o.mass;
  if (total <= 0) return {0.0, Eigen::Vector3d::Zero(), rotational + o.rotational};
  Inertia out;
  out.mass = total;
  out.com = (mass * com + o.mass * o.com) / total;
  // Parallel-axis rule: each part's inertia moved from its own centre to the common one.
  auto shift = [](double m, const Eigen::Vector3d& d) {
    return m * (d.squaredNorm() * Eigen::Matrix3d::Identity() - d * d.transpose());
  };
  out.rotational =
      rotational + shift(mass, com - out.com) + o.rotational + shift(o.mass, o.com - out.com);
  return out;
}

Inertia Inertia::transformed(const Pose& pose) const {
  return {mass, pose * com, pose.linear() * rotational * pose.linear().transpose()};
}

Inertia physicalInertia(const Inertia& in, std::string* change) {
  const Eigen::SelfAdjointEigenSolver<Matrix3> eig(in.rotational);
  Vector3 m = eig.eigenvalues();  // increasing
  const double excess = m(2) - m(0) - m(1);
  if (excess <= 1e-12 * m.cwiseAbs().sum()) return in;
  // Raising both smaller moments by the excess keeps their difference and restores c = a + b
  // with a margin of the excess.
  m(0) += excess;
  m(1) += excess;
  Inertia out = in;
  out.rotational = eig.eigenvectors() * m.asDiagonal() * eig.eigenvectors().transpose();
  if (change != nullptr) {
    *change = "principal moments raised to " + num(m(0)) + ", " + num(m(1)) + ", " + num(m(2));
  }
  return out;
}

RobotModel physicalModel(const RobotModel& model) {
  RobotModel out = model;
  for (Body& b : out.bodies) b.inertia = b.physical;
  for (Frame& f : out.frames) f.inertia = physicalInertia(f.inertia);
  out.warnings.clear();
  fillLimits(out);
  return out;
}

std::vector<std::string> RobotModel::jointNames() const {
  std::vector<std::string> out;
  for (const Joint& j : joints) {
    if (j.type != JointType::FreeFlyer) out.push_back(j.name);
  }
  return out;
}

const Frame* RobotModel::findFrame(const std::string& name) const {
  for (const Frame& f : frames) {
    if (f.name == name) return &f;
  }
  return nullptr;
}

/// What a non-finite attribute means, in the words of the checks above.
std::string nonFinite(const std::string& tag, const std::string& attr, const std::string& value) {
  if (tag == "mass") return "mass must be finite and >= 0, got " + value;
  if (tag == "inertia") return "inertia has a non-finite entry (" + attr + " = " + value + ")";
  if (tag == "axis") return "axis must be a finite, non-zero vector, got (" + value + ")";
  if (tag == "origin") return "origin is not finite (" + attr + " = \"" + value + "\")";
  if (tag == "limit") return attr + " limit is not finite, got " + value;
  return "<" + tag + "> " + attr + " is not finite, got " + value;
}

/// urdfdom reads "nan" and "inf" as 0 (or zeroes a whole inertia) after a log line, or refuses
/// the file without saying where: find non-finite numbers in the text, named by the link or
/// joint around them.
void checkNumbersInText(const std::string& xml, Checker& check) {
  static const std::regex element(R"re(<(link|joint)\s+name\s*=\s*"([^"]*)")re");
  static const std::regex bad(
      R"re(<(\w+)\b[^<>]*?\b(\w+)\s*=\s*"([^"]*\b(nan|inf|infinity)\b[^"]*)")re",
      std::regex::icase);
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), bad); it != std::sregex_iterator();
       ++it) {
    // Names and file names are text: "inf" there is a word, not a number.
    const std::string attr = (*it)[2].str();
    if (attr == "name" || attr == "filename" || attr == "link" || attr == "joint" ||
        attr == "type") {
      continue;
    }
    std::string owner = "robot";
    const auto at = it->position(0);
    for (auto e = std::sregex_iterator(xml.begin(), xml.end(), element);
         e != std::sregex_iterator() && e->position(0) <= at; ++e) {
      owner = (*e)[1].str() + " \"" + (*e)[2].str() + "\"";
    }
    check.issue(owner + ": " + nonFinite((*it)[1].str(), (*it)[2].str(), (*it)[3].str()));
  }
}

RobotModel parseUrdf(const std::string& xml, const std::string& label,
                     const ModelOptions& options) {
  const urdf::ModelInterfaceSharedPtr u = urdf::parseURDF(xml);
  if (!u || !u->getRoot()) {
    Checker numbers(options);
    checkNumbersInText(xml, numbers);
    if (!numbers.issues().empty()) {
      std::string text = label + ": invalid robot model:";
      for (const auto& i : numbers.issues()) text += "\n  " + i;
      throw Error(ErrorCode::InvalidArgument, text);
    }
    throw Error(ErrorCode::InvalidArgument,
                label +
                    ": not a valid URDF (urdfdom refused it: a revolute or prismatic joint "
                    "without <limit>, a cycle, a missing link, or malformed XML)");
  }
  Checker check(options);
  checkNumbersInText(xml, check);
  std::vector<urdf::LinkSharedPtr> links;
  u->getLinks(links);
  for (const auto& l : links) check.link(*l);
  for (const auto& [name, j] : u->joints_) check.joint(*j);
  RobotModel m;
  m.name = u->getName();
  m.floatingBase = options.floatingBase;
  // Negative or odd values do not stop the walk: every problem is found in one pass.
  Builder(m, options).root(*u->getRoot());
  checkMassless(m, options, check);
  if (!check.issues().empty()) {
    std::string text = label + ": invalid robot model:";
    for (const auto& i : check.issues()) text += "\n  " + i;
    throw Error(ErrorCode::InvalidArgument, text);
  }
  m.warnings = check.warnings();
  fillLimits(m);
  return m;
}

std::string readUrdfFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(ErrorCode::NotFound, path + ": cannot read the URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

RobotModel loadUrdfFile(const std::string& path, const ModelOptions& options) {
  return parseUrdf(readUrdfFile(path), path, options);
}

}  // namespace sot::robotics
