#include "kinematics.hpp"

namespace sot::dynamics {

namespace {

/// Adds to J (6 x nv, world axes) the columns that move a point `p` fixed to body `body`: every
/// joint from that body up to the root.
void pointColumns(const RobotModel& model, const KinematicsData& data, BodyIndex body,
                  const Eigen::Vector3d& p, Eigen::Ref<Eigen::MatrixXd> J) {
  for (BodyIndex b = body; b != kNone; b = model.bodies[b].parent) {
    const Body& bb = model.bodies[b];
    robotics::visitJoint(bb.motion, [&](const auto& joint) {
      constexpr int n = std::decay_t<decltype(joint)>::kNv;
      if constexpr (n > 0) J.middleCols<n>(bb.idx) += joint.worldColumns(data.bodyPose[b], p);
    });
  }
}

}  // namespace

KinematicsData::KinematicsData(const RobotModel& model)
    : bodyPose(model.bodies.size(), Eigen::Isometry3d::Identity()),
      relative(model.bodies.size(), Eigen::Isometry3d::Identity()),
      subtreeMass(model.bodies.size(), 0.0),
      subtreeMoment(model.bodies.size(), Eigen::Vector3d::Zero()) {}

void forwardKinematics(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    Eigen::Isometry3d& t = data.relative[i];
    robotics::visitJoint(b.motion,
                         [&](const auto& joint) { joint.calc(b.placement, q.data() + b.idx, t); });
    data.bodyPose[i] = b.parent == kNone ? t : data.bodyPose[b.parent] * t;
  }
}

Eigen::Isometry3d framePose(const KinematicsData& data, const Frame& frame) {
  return data.bodyPose[frame.body] * frame.placement;
}

void frameJacobian(const RobotModel& model, const KinematicsData& data, const Frame& frame,
                   Eigen::Ref<Eigen::MatrixXd> J, bool local) {
  J.setZero();
  const Eigen::Isometry3d pose = framePose(data, frame);
  pointColumns(model, data, frame.body, pose.translation(), J);
  if (!local) return;
  const Eigen::Matrix3d toLocal = pose.linear().transpose();
  for (Eigen::Index c = 0; c < J.cols(); ++c) {
    J.block<3, 1>(0, c) = toLocal * J.block<3, 1>(0, c);
    J.block<3, 1>(3, c) = toLocal * J.block<3, 1>(3, c);
  }
}

Eigen::Vector3d centerOfMass(const RobotModel& model, const KinematicsData& data) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    if (!model.moves(i)) continue;
    sum += model.bodies[i].inertia.mass * (data.bodyPose[i] * model.bodies[i].inertia.com);
  }
  return model.movingMass > 0 ? Eigen::Vector3d(sum / model.movingMass) : sum;
}

void comJacobian(const RobotModel& model, KinematicsData& data, Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  if (model.movingMass <= 0) return;
  const std::size_t n = model.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Inertia& in = model.bodies[i].inertia;
    data.subtreeMass[i] = in.mass;
    data.subtreeMoment[i] = in.mass * (data.bodyPose[i] * in.com);
  }
  for (std::size_t i = n; i-- > 0;) {
    const BodyIndex p = model.bodies[i].parent;
    if (p == kNone) continue;
    data.subtreeMass[p] += data.subtreeMass[i];
    data.subtreeMoment[p] += data.subtreeMoment[i];
  }
  // A joint moves its subtree's centre of mass as it would move a point there carrying the
  // subtree's share of the mass.
  for (std::size_t i = 0; i < n; ++i) {
    const Body& b = model.bodies[i];
    if (data.subtreeMass[i] <= 0) continue;
    const double share = data.subtreeMass[i] / model.movingMass;
    const Eigen::Vector3d c = data.subtreeMoment[i] / data.subtreeMass[i];
    robotics::visitJoint(b.motion, [&](const auto& joint) {
      constexpr int k = std::decay_t<decltype(joint)>::kNv;
      if constexpr (k > 0) {
        J.middleCols<k>(b.idx) =
            share * joint.worldColumns(data.bodyPose[i], c).template topRows<3>();
      }
    });
  }
}

void bodyComJacobian(const RobotModel& model, const KinematicsData& data, BodyIndex body,
                     Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  const Body& b = model.bodies[body];
  pointColumns(model, data, body, data.bodyPose[body] * b.inertia.com, J);
}

}  // namespace sot::dynamics
