// Helpers shared by the Device tests: the plugin linked in, independent rotations and the 4x4
// matrix exponential.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <sot/error.hpp>
#include <sot/plugin.hpp>
#include <sot/pool.hpp>
#include <sot/scheduler.hpp>
#include <string>

SOT_PLUGIN_DECLARE(device);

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

class DeviceTest : public ::testing::Test {
 protected:
  DeviceTest() { registerPlugin(factory_, "device", &sot_plugin_register_device); }

  /// A Device "robot" configured from `params` (a `set` per entry).
  Entity& device(const Params& params) {
    Entity& d = pool_.create(factory_, "Device", "robot");
    d.applyParams(params);
    return d;
  }

  static Params params(int nv, bool floating, const Eigen::VectorXd& state = Eigen::VectorXd()) {
    Params p;
    p.set("dimension", static_cast<std::int64_t>(nv));
    p.set("floating_base", floating);
    p.set("control_type", std::string("velocity"));
    if (state.size() != 0) p.set("state", Vector(state));
    return p;
  }

  /// Ticks [from, to) with period dt; false (with the fault in `fault_`) when one fails.
  bool run(Time from, Time to, double dt) {
    for (Time t = from; t < to; ++t) {
      if (!scheduler_.tick(t, dt)) {
        fault_ = scheduler_.fault();
        return false;
      }
    }
    return true;
  }

  Vector state() const { return pool_.signal("robot.state").peek().asVector(); }
  Vector velocity() const { return pool_.signal("robot.velocity").peek().asVector(); }

  Factory factory_;
  Pool pool_;
  Scheduler scheduler_{pool_};
  std::string fault_;
  std::mt19937 rng_{424242};
};

template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "nothing thrown";
  return {};
}

}  // namespace sot::test
