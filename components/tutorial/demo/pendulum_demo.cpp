// The seed's tutorial session, in C++: load the tutorial plugin, build the inverted pendulum and
// its feedback controller through the factory, plug them and balance the pendulum from a tilt.
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sot/error.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/pool.hpp>
#include <sot/scheduler.hpp>

#include "pendulum_model.hpp"

namespace {

constexpr double kPeriod = 0.001;
constexpr sot::Time kTicks = 10000;
constexpr double kTolerance = 1e-3;

Eigen::RowVector4d designGain(sot::Entity& pendulum) {
  sot::tutorial::PendulumParameters p;
  p.cartMass = pendulum.call("getCartMass", {}).asDouble();
  p.pendulumMass = pendulum.call("getPendulumMass", {}).asDouble();
  p.length = pendulum.call("getPendulumLength", {}).asDouble();
  return sot::tutorial::placePoles(sot::tutorial::pendulumLinearisation(p),
                                   Eigen::Vector4d(-2.0, -2.5, -3.0, -3.5));
}

int run() {
  sot::Factory factory;
  sot::PluginLoader loader(factory);
  loader.load("tutorial");

  sot::Pool pool;
  sot::Entity& a = pool.create(factory, "InvertedPendulum", "IP");
  sot::Entity& b = pool.create(factory, "FeedbackController", "K");
  std::cout << a.displaySignals() << "\n" << a.help() << "\n";

  pool.plug("IP.state", "K.state");
  pool.plug("K.force", "IP.force");
  Eigen::RowVector4d gain = designGain(a);
  b.call("setGain", {sot::Vector(gain.transpose())});
  sot::Vector tilt(4);
  tilt << 0.0, 0.1, 0.0, 0.0;
  a.signal("state").setValue(tilt);

  sot::Scheduler scheduler(pool);
  scheduler.compile();
  std::printf("gain: %s\n", sot::toString(sot::Value(sot::Vector(gain.transpose()))).c_str());
  std::printf("%8s %10s %10s %10s %10s\n", "time", "x", "theta", "dx", "dtheta");
  // Tick t integrates from t * period to (t + 1) * period.
  for (sot::Time t = 0; t < kTicks; ++t) {
    if (!scheduler.tick(t, kPeriod)) {
      std::fprintf(stderr, "tick %lld failed: %s\n", static_cast<long long>(t), scheduler.fault());
      return 1;
    }
    if ((t + 1) % 500 == 0) {
      const sot::Vector s = a.signal("state").peek().asVector();
      std::printf("%8.3f %10.5f %10.5f %10.5f %10.5f\n", (t + 1) * kPeriod, s(0), s(1), s(2), s(3));
    }
  }
  const sot::Vector s = a.signal("state").peek().asVector();
  bool converged = s.cwiseAbs().maxCoeff() < kTolerance;
  std::printf("%s: |state|_inf = %.2e after %.1f s\n", converged ? "balanced" : "NOT balanced",
              s.cwiseAbs().maxCoeff(), kTicks * kPeriod);
  return converged ? 0 : 1;
}

}  // namespace

int main() {
  try {
    return run();
  } catch (const sot::Error& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
}
