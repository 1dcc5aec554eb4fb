// Independent references for the Lie group tests: rotations composed from Eigen's axis-angles
// and the 4x4 matrix exponential by scaling and squaring.
#pragma once

#include <Eigen/Geometry>
#include <cmath>

namespace sot::test {

/// R = Rz(yaw) Ry(pitch) Rx(roll), composed from axis-angle rotations (not the code's formula).
inline Eigen::Matrix3d rotationFromRpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

/// exp(A) by scaling and squaring of its Taylor series: a second algorithm for SE(3) motion.
inline Eigen::Matrix4d expm(const Eigen::Matrix4d& A) {
  int squarings = 0;
  double norm = A.cwiseAbs().rowwise().sum().maxCoeff();
  while (norm > 0.25) {
    norm /= 2;
    ++squarings;
  }
  const Eigen::Matrix4d B = A / std::pow(2.0, squarings);
  Eigen::Matrix4d sum = Eigen::Matrix4d::Identity(), term = Eigen::Matrix4d::Identity();
  for (int k = 1; k < 30; ++k) {
    term = term * B / k;
    sum += term;
  }
  for (int i = 0; i < squarings; ++i) sum = sum * sum;
  return sum;
}

/// The 4x4 matrix of the body twist (v, w).
inline Eigen::Matrix4d twistMatrix(const Eigen::Vector3d& v, const Eigen::Vector3d& w) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.topLeftCorner<3, 3>() << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  m.topRightCorner<3, 1>() = v;
  return m;
}

/// The pose of a free-flyer q (x, y, z, roll, pitch, yaw).
inline Eigen::Matrix4d poseOf(const Eigen::VectorXd& q) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  m.topLeftCorner<3, 3>() = rotationFromRpy(q[3], q[4], q[5]);
  m.topRightCorner<3, 1>() = q.head<3>();
  return m;
}

}  // namespace sot::test
