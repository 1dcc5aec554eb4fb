#include "chain.hpp"

#include <cmath>

namespace sot::features::test {

namespace {

Eigen::Matrix3d hat(const Eigen::Vector3d& w) {
  Eigen::Matrix3d s;
  s << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return s;
}

Pose jointMotion(const Eigen::Vector3d& axis, bool prismatic, double q) {
  Pose m = Pose::Identity();
  if (prismatic) {
    m.translation() = q * axis;
  } else {
    m.linear() = Eigen::AngleAxisd(q, axis).toRotationMatrix();
  }
  return m;
}

}  // namespace

Eigen::Matrix3d rpyToRotation(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll), sr = std::sin(roll);
  const double cp = std::cos(pitch), sp = std::sin(pitch);
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  Eigen::Matrix3d rx, ry, rz;
  rx << 1, 0, 0, 0, cr, -sr, 0, sr, cr;
  ry << cp, 0, sp, 0, 1, 0, -sp, 0, cp;
  rz << cy, -sy, 0, sy, cy, 0, 0, 0, 1;
  return rz * ry * rx;
}

Eigen::Vector3d rotationToRpy(const Eigen::Matrix3d& r) {
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
  return {std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))};
}

Pose displaced(const Pose& m, const Twist& xi, double h) {
  Pose step = Pose::Identity();
  const Eigen::Vector3d w = xi.tail<3>() * h;
  if (w.norm() > 0) step.linear() = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
  step.translation() = xi.head<3>() * h;
  return m * step;
}

Eigen::Matrix<double, 6, 6> adjointOf(const Pose& amb) {
  Eigen::Matrix<double, 6, 6> ad = Eigen::Matrix<double, 6, 6>::Zero();
  ad.topLeftCorner<3, 3>() = amb.linear();
  ad.bottomRightCorner<3, 3>() = amb.linear();
  ad.topRightCorner<3, 3>() = hat(amb.translation()) * amb.linear();
  return ad;
}

Twist bodyVelocity(const Pose& minus, const Pose& mid, const Pose& plus, double h) {
  const Eigen::Matrix3d rt = mid.linear().transpose();
  const Eigen::Matrix3d w = rt * (plus.linear() - minus.linear()) / (2 * h);
  Twist xi;
  xi.head<3>() = rt * (plus.translation() - minus.translation()) / (2 * h);
  xi.tail<3>() << 0.5 * (w(2, 1) - w(1, 2)), 0.5 * (w(0, 2) - w(2, 0)), 0.5 * (w(1, 0) - w(0, 1));
  return xi;
}

Pose Chain::base(const Vector& q) const {
  Pose b = Pose::Identity();
  if (floating) {
    b.translation() = q.head<3>();
    b.linear() = rpyToRotation(q(3), q(4), q(5));
  }
  return b;
}

Pose Chain::link(const Vector& q, int i) const {
  Pose m = base(q);
  const int first = floating ? 6 : 0;
  for (int j = 0; j <= i; ++j) {
    const auto k = static_cast<std::size_t>(j);
    m = m * offsets[k] * jointMotion(axes[k], prismatic[k], q(first + j));
  }
  return m;
}

Matrix Chain::jacobian(const Vector& q, int i) const {
  Matrix jac = Matrix::Zero(6, nv());
  const Pose inverse = link(q, i).inverse();
  const int first = floating ? 6 : 0;
  if (floating) jac.leftCols<6>() = adjointOf(inverse * base(q));
  for (int j = 0; j <= i; ++j) {
    const auto k = static_cast<std::size_t>(j);
    Twist xi = Twist::Zero();
    if (prismatic[k]) {
      xi.head<3>() = axes[k];
    } else {
      xi.tail<3>() = axes[k];
    }
    jac.col(first + j) = adjointOf(inverse * link(q, j)) * xi;
  }
  return jac;
}

Eigen::Vector3d Chain::com(const Vector& q) const {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  double mass = 0;
  for (int i = 0; i < joints(); ++i) {
    c += (i + 1) * link(q, i).translation();
    mass += i + 1;
  }
  return c / mass;
}

Matrix Chain::jcom(const Vector& q) const {
  Matrix jac = Matrix::Zero(3, nv());
  double mass = 0;
  for (int i = 0; i < joints(); ++i) {
    jac += (i + 1) * link(q, i).linear() * jacobian(q, i).topRows<3>();
    mass += i + 1;
  }
  return jac / mass;
}

Vector Chain::move(const Vector& q, int k, double h) const {
  Vector out = q;
  if (floating && k < 6) {
    const Pose b = displaced(base(q), Twist::Unit(k), h);
    out.head<3>() = b.translation();
    out.segment<3>(3) = rotationToRpy(b.linear());
  } else {
    out(k) += h;
  }
  return out;
}

Vector Chain::randomConfiguration(std::mt19937& rng) const {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Vector q(nv());
  for (int i = 0; i < nv(); ++i) q(i) = 1.5 * u(rng);
  if (floating) q.segment<3>(3) *= 0.6;  // keep away from pitch = pi/2 and yaw = pi
  return q;
}

Chain randomChain(std::mt19937& rng, int joints, bool floating) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto unit = [&] { return Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized(); };
  Chain c;
  c.floating = floating;
  for (int i = 0; i < joints; ++i) {
    Pose offset = Pose::Identity();
    offset.linear() = Eigen::AngleAxisd(3.0 * u(rng), unit()).toRotationMatrix();
    offset.translation() = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    c.offsets.push_back(offset);
    c.axes.push_back(unit());
    c.prismatic.push_back(u(rng) > 0.5);
  }
  return c;
}

}  // namespace sot::features::test
