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
    : bodyPose(model.bodies.size(), Eigen::Isometry3d::Identity()) {}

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
    Eigen::Isometry3d t = b.parent < 0
                              ? Eigen::Isometry3d::Identity()
                              : data.bodyPose[static_cast<std::size_t>(b.parent)] * b.placement;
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
    data.bodyPose[i] = t;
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

void comJacobian(const RobotModel& model, const KinematicsData& data,
                 Eigen::Ref<Eigen::MatrixXd> J) {
  J.setZero();
  if (model.totalMass <= 0) return;
  for (std::size_t i = 0; i < model.bodies.size(); ++i) {
    const double share = model.bodies[i].inertia.mass / model.totalMass;
    if (share == 0) continue;
    const Eigen::Vector3d c = data.bodyPose[i] * model.bodies[i].inertia.com;
    pointColumns(model, data, static_cast<int>(i), c, share, false, J);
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
