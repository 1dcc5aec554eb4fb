#include "kinematics.hpp"

namespace sot::dynamics {

namespace {

/// Adds, to the world-frame rows of J (linear on top, then angular when `angular`), `weight`
/// times the columns that move a point `p` fixed to body `body`: every joint from that body up
/// to the root.
void pointColumns(const RobotModel& model, const KinematicsData& data, int body,
                  const Eigen::Vector3d& p, double weight, bool angular,
                  Eigen::Ref<Eigen::MatrixXd> J) {
  for (int b = body; b >= 0; b = model.bodies[static_cast<std::size_t>(b)].parent) {
    const int ji = model.bodies[static_cast<std::size_t>(b)].joint;
    if (ji < 0) continue;
    const Joint& j = model.joints[static_cast<std::size_t>(ji)];
    const Eigen::Isometry3d& t = data.bodyPose[static_cast<std::size_t>(b)];
    if (j.type == JointType::FreeFlyer) {
      // v's base part is expressed in the base frame.
      J.block<3, 3>(0, j.q) += weight * t.linear();
      J.block<3, 3>(0, j.q + 3) -= weight * crossMatrix(p - t.translation()) * t.linear();
      if (angular) J.block<3, 3>(3, j.q + 3) += weight * t.linear();
      continue;
    }
    const Eigen::Vector3d axis = t.linear() * j.axis;
    if (j.type == JointType::Prismatic) {
      J.block<3, 1>(0, j.q) += weight * axis;
    } else {
      J.block<3, 1>(0, j.q) += weight * axis.cross(p - t.translation());
      if (angular) J.block<3, 1>(3, j.q) += weight * axis;
    }
  }
}

}  // namespace

KinematicsData::KinematicsData(const RobotModel& model)
    : bodyPose(model.bodies.size(), Eigen::Isometry3d::Identity()),
      relative(model.bodies.size(), Eigen::Isometry3d::Identity()),
      subtreeMass(model.bodies.size(), 0.0),
      subtreeMoment(model.bodies.size(), Eigen::Vector3d::Zero()) {}

Eigen::Matrix3d crossMatrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

void forwardKinematics(const RobotModel& model, KinematicsData& data, const Eigen::VectorXd& q) {
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const Body& b = model.bodies[i];
    Eigen::Isometry3d& t = data.relative[i];
    t = b.placement;
    if (b.joint >= 0) {
      const Joint& j = model.joints[static_cast<std::size_t>(b.joint)];
      if (j.type == JointType::FreeFlyer) {
        t.translation() = q.segment<3>(j.q);
        t.linear() = rotationFromRpy(q(j.q + 3), q(j.q + 4), q(j.q + 5));
      } else if (j.type == JointType::Prismatic) {
        t.translation() += t.linear() * (j.axis * q(j.q));
      } else {
        t.linear() = t.linear() * Eigen::AngleAxisd(q(j.q), j.axis).toRotationMatrix();
      }
    }
    data.bodyPose[i] = b.parent < 0 ? t : data.bodyPose[static_cast<std::size_t>(b.parent)] * t;
  }
}

Eigen::Isometry3d framePose(const KinematicsData& data, const Frame& frame) {
  return data.bodyPose[static_cast<std::size_t>(frame.body)] * frame.placement;
}

void frameJacobian(const RobotModel& model, const KinematicsData& data, const Frame& frame,
                   Eigen::Ref<Eigen::MatrixXd> J, bool local) {
  J.setZero();
  const Eigen::Isometry3d pose = framePose(data, frame);
  pointColumns(model, data, frame.body, pose.translation(), 1.0, true, J);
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
    sum += model.bodies[i].inertia.mass * (data.bodyPose[i] * model.bodies[i].inertia.com);
  }
  return model.totalMass > 0 ? Eigen::Vector3d(sum / model.totalMass) : sum;
}

void comJacobian(const RobotModel& model, KinematicsData& data, Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  if (model.totalMass <= 0) return;
  const std::size_t n = model.bodies.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Inertia& in = model.bodies[i].inertia;
    data.subtreeMass[i] = in.mass;
    data.subtreeMoment[i] = in.mass * (data.bodyPose[i] * in.com);
  }
  for (std::size_t i = n; i-- > 0;) {
    const int p = model.bodies[i].parent;
    if (p < 0) continue;
    data.subtreeMass[static_cast<std::size_t>(p)] += data.subtreeMass[i];
    data.subtreeMoment[static_cast<std::size_t>(p)] += data.subtreeMoment[i];
  }
  // A joint moves its subtree's centre of mass as it would move a point there carrying the
  // subtree's share of the mass.
  const double scale = 1.0 / model.totalMass;
  for (std::size_t i = 0; i < n; ++i) {
    const int ji = model.bodies[i].joint;
    if (ji < 0) continue;
    const Joint& j = model.joints[static_cast<std::size_t>(ji)];
    const Eigen::Isometry3d& t = data.bodyPose[i];
    const double share = scale * data.subtreeMass[i];
    const Eigen::Vector3d lever =
        scale * (data.subtreeMoment[i] - data.subtreeMass[i] * t.translation());
    if (j.type == JointType::FreeFlyer) {
      J.block<3, 3>(0, j.q) = share * t.linear();
      J.block<3, 3>(0, j.q + 3) = -crossMatrix(lever) * t.linear();
    } else if (j.type == JointType::Prismatic) {
      J.col(j.q) = share * (t.linear() * j.axis);
    } else {
      J.col(j.q) = (t.linear() * j.axis).cross(lever);
    }
  }
}

void bodyComJacobian(const RobotModel& model, const KinematicsData& data, int body,
                     Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  const Body& b = model.bodies[static_cast<std::size_t>(body)];
  const Eigen::Vector3d c = data.bodyPose[static_cast<std::size_t>(body)] * b.inertia.com;
  pointColumns(model, data, body, c, 1.0, true, J);
}

}  // namespace sot::dynamics
