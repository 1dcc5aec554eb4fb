#pragma once

// Private to simbody_engine.cpp, the only file that includes it (and the only translation unit
// that includes Simbody): the multibody system built from the URDF, and conversions between
// Eigen and SimTK. Never `using namespace SimTK` here: SimTK's names break Eigen.

#include <Simbody.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <map>
#include <robot_model.hpp>
#include <sot/error.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace sot::dynamics::simbody_detail {

using SimTK::MobilizedBody;
using SimTK::MobilizedBodyIndex;
using SimTK::Rotation;
using SimTK::Transform;
using SimTK::Vec3;

inline Vec3 toSim(const Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }
inline Eigen::Vector3d toEigen(const Vec3& v) { return {v[0], v[1], v[2]}; }

inline Eigen::Matrix3d toEigen(const Rotation& r) {
  Eigen::Matrix3d out;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) out(i, j) = r.asMat33()(i, j);
  }
  return out;
}

inline SimTK::Vector toSim(const Eigen::VectorXd& v) {
  SimTK::Vector out(static_cast<int>(v.size()));
  for (int i = 0; i < out.size(); ++i) out[i] = v(i);
  return out;
}

inline Eigen::VectorXd toEigen(const SimTK::Vector& v) {
  Eigen::VectorXd out(v.size());
  for (int i = 0; i < v.size(); ++i) out(i) = v[i];
  return out;
}

inline Eigen::MatrixXd toEigen(const SimTK::Matrix& m) {
  Eigen::MatrixXd out(m.nrow(), m.ncol());
  for (int i = 0; i < m.nrow(); ++i) {
    for (int j = 0; j < m.ncol(); ++j) out(i, j) = m(i, j);
  }
  return out;
}

inline Transform toSim(const urdf::Pose& p) {
  // SimTK::Quaternion takes (w, x, y, z) and normalises; urdf::Rotation stores x, y, z, w.
  const SimTK::Quaternion q(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z);
  return Transform(Rotation(q), Vec3(p.position.x, p.position.y, p.position.z));
}

using LinkInertia = robotics::Inertia;

/// Simbody wants the inertia about the body origin: the parallel-axis rule.
inline SimTK::MassProperties massProperties(const LinkInertia& in) {
  if (in.mass <= 0) return SimTK::MassProperties(0, Vec3(0), SimTK::Inertia(0));
  const Eigen::Vector3d& c = in.com;
  const Eigen::Matrix3d o =
      in.rotational + in.mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  const SimTK::SymMat33 sym(o(0, 0), o(1, 0), o(1, 1), o(2, 0), o(2, 1), o(2, 2));
  return SimTK::MassProperties(in.mass, toSim(c), SimTK::Inertia(sym));
}

/// Builds the multibody system from the URDF: one Simbody body per link, a Pin, Slider or Weld
/// per joint, a Free mobilizer or a Weld to Ground for the root.
class SystemBuilder {
 public:
  SystemBuilder(const RobotModel& model, const urdf::ModelInterface& urdf,
                SimTK::SimbodyMatterSubsystem& matter)
      : model_(model), urdf_(urdf), matter_(matter) {
    for (const Frame& f : model_.frames) {
      if (f.kind == Frame::Kind::Link) given_[f.name] = robotics::physicalInertia(f.inertia);
    }
    regularised();
  }

  /// Throws sot::Error listing every link Simbody cannot represent.
  void build(const std::string& label) {
    const urdf::Link& root = *urdf_.getRoot();
    const SimTK::Body::Rigid body(massOf(root));
    MobilizedBody& ground = matter_.updGround();
    const MobilizedBodyIndex index =
        model_.floatingBase
            ? MobilizedBody::Free(ground, Transform(), body, Transform()).getMobilizedBodyIndex()
            : MobilizedBody::Weld(ground, Transform(), body, Transform()).getMobilizedBodyIndex();
    links[root.name] = index;
    children(root, index);
    if (issues_.empty()) return;
    std::string text = label + ": not representable in Simbody:";
    for (const auto& i : issues_) text += "\n  " + i;
    throw Error(ErrorCode::InvalidArgument, text);
  }

  std::map<std::string, MobilizedBodyIndex> links;   ///< URDF link -> its body
  std::map<std::string, MobilizedBodyIndex> joints;  ///< moving URDF joint -> the body it moves

 private:
  /// The model gives the moving bodies that carry no mass a small one (Body::physical). Such a
  /// body is a group of massless links in the URDF: its first link gets that inertia, the
  /// others none, so that both engines simulate the same robot.
  void regularised() {
    for (std::size_t b = 0; b < model_.bodies.size(); ++b) {
      const Body& body = model_.bodies[b];
      const Frame* own = model_.findFrame(body.name);
      double linkMass = 0;
      for (const Frame& f : model_.frames) {
        if (f.kind == Frame::Kind::Link && f.body == b) linkMass += f.inertia.mass;
      }
      if (linkMass > 0 || body.physical.mass <= 0 || own == nullptr) continue;
      for (const Frame& f : model_.frames) {
        if (f.kind == Frame::Kind::Link && f.body == b) given_[f.name] = {};
      }
      // The body's inertia, seen from its first link's frame.
      given_[body.name] = body.physical.transformed(own->placement.inverse());
    }
  }

  SimTK::MassProperties massOf(const urdf::Link& link) {
    const auto it = given_.find(link.name);
    const LinkInertia in = it != given_.end() ? it->second : LinkInertia{};
    if (in.mass <= 0 && in.rotational.cwiseAbs().maxCoeff() > 0) {
      issues_.push_back("link \"" + link.name + "\": Simbody has no inertia without mass");
      return massProperties(LinkInertia{});
    }
    return massProperties(in);
  }

  void children(const urdf::Link& link, MobilizedBodyIndex parentIndex) {
    for (const urdf::JointSharedPtr& j : link.child_joints) {
      const urdf::LinkConstSharedPtr child = urdf_.getLink(j->child_link_name);
      if (!child) continue;
      const SimTK::Body::Rigid body(massOf(*child));
      MobilizedBody& parent = matter_.updMobilizedBody(parentIndex);
      const Transform origin = toSim(j->parent_to_joint_origin_transform);
      const SimTK::UnitVec3 axis(j->axis.x, j->axis.y, j->axis.z);
      MobilizedBodyIndex index;
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS) {
        // Pin turns about Z of its frames: rotate both so that Z is the URDF axis.
        const Transform r(Rotation(axis, SimTK::ZAxis));
        index = MobilizedBody::Pin(parent, origin * r, body, r).getMobilizedBodyIndex();
        joints[j->name] = index;
      } else if (j->type == urdf::Joint::PRISMATIC) {
        // Slider moves along X of its frames.
        const Transform r(Rotation(axis, SimTK::XAxis));
        index = MobilizedBody::Slider(parent, origin * r, body, r).getMobilizedBodyIndex();
        joints[j->name] = index;
      } else if (j->type == urdf::Joint::FIXED) {
        index = MobilizedBody::Weld(parent, origin, body, Transform()).getMobilizedBodyIndex();
      } else {
        issues_.push_back("joint \"" + j->name +
                          "\": only revolute, continuous, prismatic and fixed joints");
        continue;
      }
      links[child->name] = index;
      children(*child, index);
    }
  }

  const RobotModel& model_;
  const urdf::ModelInterface& urdf_;
  SimTK::SimbodyMatterSubsystem& matter_;
  std::map<std::string, LinkInertia> given_;
  std::vector<std::string> issues_;
};

}  // namespace sot::dynamics::simbody_detail
