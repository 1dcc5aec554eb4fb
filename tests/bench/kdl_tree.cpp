#include "kdl_tree.hpp"

#include <cmath>
#include <kinematics.hpp>
#include <stdexcept>

namespace sot::bench {

namespace {

using dynamics::Body;
using dynamics::Joint;
using dynamics::JointType;
using dynamics::RobotModel;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

KDL::Vector toKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

KDL::RigidBodyInertia toKdl(const dynamics::Inertia& in) {
  const Eigen::Matrix3d& i = in.rotational;
  return KDL::RigidBodyInertia(
      in.mass, toKdl(in.com),
      KDL::RotationalInertia(i(0, 0), i(1, 1), i(2, 2), i(0, 1), i(0, 2), i(1, 2)));
}

void add(KdlModel& kdl, const KDL::Segment& segment, const std::string& hook) {
  if (!kdl.tree.addSegment(segment, hook)) {
    throw std::runtime_error("KDL refused segment " + segment.getName() + " on " + hook);
  }
}

}  // namespace

std::string frameSegmentName(const dynamics::Frame& frame) {
  return std::string(frame.kind == dynamics::Frame::Kind::Link ? "link:" : "joint:") + frame.name;
}

KDL::Frame toKdl(const Eigen::Isometry3d& pose) {
  const Eigen::Matrix3d& r = pose.linear();
  return KDL::Frame(KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0),
                                  r(2, 1), r(2, 2)),
                    toKdl(Eigen::Vector3d(pose.translation())));
}

Eigen::Isometry3d toEigen(const KDL::Frame& frame) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = frame.M(r, c);
    pose.translation()(r) = frame.p(r);
  }
  return pose;
}

KdlModel::KdlModel(const RobotModel& model, const std::vector<const dynamics::Frame*>& frames) {
  KdlModel& kdl = *this;
  kdl.bodySegment.resize(model.bodies.size());
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    const std::string name = "body:" + b.name;
    kdl.bodySegment[i] = name;
    const KDL::RigidBodyInertia inertia = toKdl(b.inertia);
    if (b.parent == dynamics::kNone) {
      if (b.joint != dynamics::kNone && model.joints[b.joint].type == JointType::FreeFlyer) {
        // World -> x -> y -> z -> yaw -> pitch -> roll, the last segment being the base.
        add(kdl, KDL::Segment("base:x", KDL::Joint("base:x", KDL::Joint::TransX)), "world");
        add(kdl, KDL::Segment("base:y", KDL::Joint("base:y", KDL::Joint::TransY)), "base:x");
        add(kdl, KDL::Segment("base:z", KDL::Joint("base:z", KDL::Joint::TransZ)), "base:y");
        add(kdl, KDL::Segment("base:yaw", KDL::Joint("base:yaw", KDL::Joint::RotZ)), "base:z");
        add(kdl, KDL::Segment("base:pitch", KDL::Joint("base:pitch", KDL::Joint::RotY)),
            "base:yaw");
        add(kdl,
            KDL::Segment(name, KDL::Joint("base:roll", KDL::Joint::RotX), KDL::Frame::Identity(),
                         inertia),
            "base:pitch");
        kdl.baseQ = static_cast<int>(model.joints[b.joint].q);
      } else {
        // The native kinematics put a fixed root at the world's origin.
        add(kdl, KDL::Segment(name, KDL::Joint(KDL::Joint::Fixed), KDL::Frame::Identity(), inertia),
            "world");
      }
      continue;
    }
    const std::string& hook = kdl.bodySegment[b.parent];
    if (b.joint == dynamics::kNone) {
      add(kdl, KDL::Segment(name, KDL::Joint(KDL::Joint::Fixed), toKdl(b.placement), inertia),
          hook);
      continue;
    }
    const Joint& j = model.joints[b.joint];
    if (j.type == JointType::FreeFlyer) throw std::runtime_error("free flyer below the root");
    const Eigen::Vector3d axis = b.placement.linear() * j.axis;  // in the parent body
    const KDL::Joint joint(
        j.name, toKdl(Eigen::Vector3d(b.placement.translation())), toKdl(axis),
        j.type == JointType::Prismatic ? KDL::Joint::TransAxis : KDL::Joint::RotAxis);
    add(kdl, KDL::Segment(name, joint, toKdl(b.placement), inertia), hook);
  }
  for (const dynamics::Frame* f : frames) {
    add(kdl, KDL::Segment(frameSegmentName(*f), KDL::Joint(KDL::Joint::Fixed), toKdl(f->placement)),
        kdl.bodySegment[f->body]);
  }

  kdl.nj = kdl.tree.getNrOfJoints();
  if (kdl.nj != static_cast<unsigned>(model.nv)) {
    throw std::runtime_error("KDL tree has " + std::to_string(kdl.nj) + " joints, model nv " +
                             std::to_string(model.nv));
  }
  const KDL::SegmentMap& segments = kdl.tree.getSegments();
  auto qnr = [&](const std::string& name) { return segments.at(name).q_nr; };
  kdl.kdlIndex.assign(static_cast<std::size_t>(model.nv), 0);
  for (const Joint& j : model.joints) {
    if (j.type == JointType::FreeFlyer) {
      const char* names[6] = {"base:x", "base:y", "base:z", nullptr, "base:pitch", "base:yaw"};
      for (int k = 0; k < 6; ++k) {
        kdl.kdlIndex[static_cast<std::size_t>(j.q + k)] =
            names[k] != nullptr ? qnr(names[k]) : qnr(kdl.bodySegment[j.body]);
      }
    } else {
      kdl.kdlIndex[static_cast<std::size_t>(j.q)] = qnr(kdl.bodySegment[j.body]);
    }
  }

  // The walk: the base's chain, then the bodies in the model's order (parents first).
  auto push = [&](const std::string& name, int parent) {
    kdl.walk.push_back(&segments.at(name));
    kdl.walkParent.push_back(parent);
    return static_cast<int>(kdl.walk.size()) - 1;
  };
  int chainEnd = -1;
  if (kdl.baseQ >= 0) {
    for (const char* n : {"base:x", "base:y", "base:z", "base:yaw", "base:pitch"}) {
      chainEnd = push(n, chainEnd);
    }
  }
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const dynamics::BodyIndex p = model.bodies[i].parent;
    kdl.bodyWalk.push_back(
        push(kdl.bodySegment[i], p == dynamics::kNone ? chainEnd : kdl.bodyWalk[p]));
  }
}

void toKdlPositions(const KdlModel& kdl, const Eigen::VectorXd& q, KDL::JntArray& out) {
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    out(kdl.kdlIndex[static_cast<std::size_t>(i)]) = q(i);
  }
}

Matrix6d baseVelocityMap(const KdlModel& kdl, const Eigen::VectorXd& q) {
  Matrix6d B = Matrix6d::Identity();
  if (kdl.baseQ < 0) return B;
  const double roll = q(kdl.baseQ + 3);
  const double pitch = q(kdl.baseQ + 4);
  const double yaw = q(kdl.baseQ + 5);
  const Eigen::Matrix3d R = robotics::rpyToRotation(roll, pitch, yaw);
  const Eigen::Matrix3d Rx = Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()).toRotationMatrix();
  // omega (base frame) = E (roll, pitch, yaw rates): each rate turns about its own axis, seen
  // from the base.
  Eigen::Matrix3d E;
  E.col(0) = Eigen::Vector3d::UnitX();
  E.col(1) = Rx.transpose() * Eigen::Vector3d::UnitY();
  E.col(2) = R.transpose() * Eigen::Vector3d::UnitZ();
  B.topLeftCorner<3, 3>() = R;
  B.bottomRightCorner<3, 3>() = E.inverse();
  return B;
}

void toKdlVelocities(const KdlModel& kdl, const Matrix6d& B, const Eigen::VectorXd& v,
                     KDL::JntArray& out) {
  for (Eigen::Index i = 0; i < v.size(); ++i) out(kdl.kdlIndex[static_cast<std::size_t>(i)]) = v(i);
  if (kdl.baseQ < 0) return;
  const Eigen::Matrix<double, 6, 1> rates = B * v.segment<6>(kdl.baseQ);
  for (int k = 0; k < 6; ++k) out(kdl.kdlIndex[static_cast<std::size_t>(kdl.baseQ + k)]) = rates(k);
}

void toKdlBiasAccelerations(const KdlModel& kdl, const Matrix6d& B, const Eigen::VectorXd& q,
                            const Eigen::VectorXd& v, KDL::JntArray& out) {
  out.data.setZero();
  if (kdl.baseQ < 0) return;
  const Eigen::Vector3d linear = v.segment<3>(kdl.baseQ);
  const Eigen::Vector3d omega = v.segment<3>(kdl.baseQ + 3);
  // d(R v)/dt = R (omega x v), R's rate being R [omega]x for an angular velocity in the base.
  const Eigen::Vector3d position = B.topLeftCorner<3, 3>() * omega.cross(linear);
  // The Euler-angle rates are E^-1(roll, pitch) omega, with
  // E^-1 = [1, sr tp, cr tp; 0, cr, -sr; 0, sr / cp, cr / cp].
  const Eigen::Vector3d rates = B.bottomRightCorner<3, 3>() * omega;
  const double sr = std::sin(q(kdl.baseQ + 3));
  const double cr = std::cos(q(kdl.baseQ + 3));
  const double cp = std::cos(q(kdl.baseQ + 4));
  const double tp = std::tan(q(kdl.baseQ + 4));
  Eigen::Matrix3d dRoll;  // dE^-1 / droll
  dRoll << 0, cr * tp, -sr * tp, 0, -sr, -cr, 0, cr / cp, -sr / cp;
  Eigen::Matrix3d dPitch;  // dE^-1 / dpitch
  dPitch << 0, sr / (cp * cp), cr / (cp * cp), 0, 0, 0, 0, sr * tp / cp, cr * tp / cp;
  const Eigen::Vector3d angles = (rates(0) * dRoll + rates(1) * dPitch) * omega;
  for (int k = 0; k < 3; ++k) {
    out(kdl.kdlIndex[static_cast<std::size_t>(kdl.baseQ + k)]) = position(k);
    out(kdl.kdlIndex[static_cast<std::size_t>(kdl.baseQ + 3 + k)]) = angles(k);
  }
}

void fromKdlJacobian(const KdlModel& kdl, const Matrix6d& B, const KDL::Jacobian& jac, int rows,
                     Eigen::Ref<Eigen::MatrixXd> J) {
  for (Eigen::Index i = 0; i < J.cols(); ++i) {
    J.col(i) = jac.data.col(kdl.kdlIndex[static_cast<std::size_t>(i)]).head(rows);
  }
  if (kdl.baseQ < 0) return;
  // At most 6 rows: no allocation.
  const Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> base = J.middleCols<6>(kdl.baseQ);
  J.middleCols<6>(kdl.baseQ).noalias() = base * B;
}

void fromKdlForces(const KdlModel& kdl, const Matrix6d& B, const KDL::JntArray& tau,
                   Eigen::Ref<Eigen::VectorXd> out) {
  for (Eigen::Index i = 0; i < out.size(); ++i) {
    out(i) = tau(kdl.kdlIndex[static_cast<std::size_t>(i)]);
  }
  if (kdl.baseQ < 0) return;
  const Eigen::Matrix<double, 6, 1> base = out.segment<6>(kdl.baseQ);
  out.segment<6>(kdl.baseQ).noalias() = B.transpose() * base;
}

void fromKdlMassMatrix(const KdlModel& kdl, const Matrix6d& B, const Eigen::MatrixXd& Mkdl,
                       Eigen::Ref<Eigen::MatrixXd> M) {
  for (Eigen::Index c = 0; c < M.cols(); ++c) {
    const auto kc = kdl.kdlIndex[static_cast<std::size_t>(c)];
    for (Eigen::Index r = 0; r < M.rows(); ++r) {
      M(r, c) = Mkdl(kdl.kdlIndex[static_cast<std::size_t>(r)], kc);
    }
  }
  if (kdl.baseQ < 0) return;
  const Eigen::Index b = kdl.baseQ;
  const Eigen::Index n = M.rows();
  // Rows of the base: B^T M; then its columns: M B.
  for (Eigen::Index c = 0; c < n; ++c) {
    const Eigen::Matrix<double, 6, 1> col = M.block<6, 1>(b, c);
    M.block<6, 1>(b, c).noalias() = B.transpose() * col;
  }
  for (Eigen::Index r = 0; r < n; ++r) {
    const Eigen::Matrix<double, 1, 6> row = M.block<1, 6>(r, b);
    M.block<1, 6>(r, b).noalias() = row * B;
  }
}

}  // namespace sot::bench
