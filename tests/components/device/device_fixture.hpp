// Helpers shared by the Device tests: the plugin linked in, and (from the robotics tests)
// independent rotations and the 4x4 matrix exponential.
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

#include "../robotics/lie_reference.hpp"

SOT_PLUGIN_DECLARE(device);

namespace sot::test {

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
