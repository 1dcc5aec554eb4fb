#pragma once

#include <cmath>
#include <limits>
#include <sot/entity.hpp>
#include <sot/plugin.hpp>

// Test-local entities for the SOT: tasks fed by constants and a robot that integrates the
// control. Registered as the plugin "solvertest".

namespace sot::solver::test {

/// jacobian = J, task = b (1 + swing sin(0.05 t)): a level J qdot = task whose target can move.
/// `corrupt` = (row, column, kind) makes that Jacobian entry NaN (kind 0), +inf (1) or -inf (2),
/// as a diverging computation would: constants refuse non-finite numbers.
class TestTask : public Entity {
 public:
  explicit TestTask(const std::string& name) : Entity(name) {}

 private:
  void jacobian(Matrix& m, Time t) {
    m = J_(t);
    const Vector& c = corrupt_(t);
    if (c.size() != 3) return;
    const double inf = std::numeric_limits<double>::infinity();
    const double kinds[] = {std::numeric_limits<double>::quiet_NaN(), inf, -inf};
    m(static_cast<Eigen::Index>(c(0)), static_cast<Eigen::Index>(c(1))) =
        kinds[static_cast<int>(c(2))];
  }
  Input<Matrix> J_{this, "J"};
  Input<Vector> b_{this, "b"};
  Input<double> swing_{this, "swing", 0.0};
  Input<Vector> corrupt_{this, "corrupt", Vector()};
  Output<Matrix> jacobian_{
      this, "jacobian", [this](Matrix& m, Time t) { jacobian(m, t); }, {&J_, &corrupt_}};
  Output<Vector> task_{this,
                       "task",
                       [this](Vector& v, Time t) {
                         v = b_(t) * (1.0 + swing_(t) * std::sin(0.05 * static_cast<double>(t)));
                       },
                       {&b_, &swing_},
                       Recompute::EveryTick};
};

/// jacobian = J, taskMin = lo + s, taskMax = hi + s, s = swing sin(0.05 t): an inequality level.
class TestBounds : public Entity {
 public:
  explicit TestBounds(const std::string& name) : Entity(name) {}

 private:
  double shift(Time t) { return swing_(t) * std::sin(0.05 * static_cast<double>(t)); }
  Input<Matrix> J_{this, "J"};
  Input<Vector> lo_{this, "lo"};
  Input<Vector> hi_{this, "hi"};
  Input<double> swing_{this, "swing", 0.0};
  Output<Matrix> jacobian_{this, "jacobian", [this](Matrix& m, Time t) { m = J_(t); }, {&J_}};
  Output<Vector> taskMin_{this,
                          "taskMin",
                          [this](Vector& v, Time t) { v = lo_(t).array() + shift(t); },
                          {&lo_, &swing_},
                          Recompute::EveryTick};
  Output<Vector> taskMax_{this,
                          "taskMax",
                          [this](Vector& v, Time t) { v = hi_(t).array() + shift(t); },
                          {&hi_, &swing_},
                          Recompute::EveryTick};
};

/// state(t) = state(t-1) + period * control(t): a fixed-base robot (its state set first).
class TestRobot : public Entity {
 public:
  explicit TestRobot(const std::string& name) : Entity(name) {
    setPeriodic(true);
    evaluateEachTick(control_);
  }
  void tick(const TickContext& ctx) override {
    state_.mutableValue() += ctx.period * control_(ctx.time);
    state_.commit(ctx.time);
  }

 private:
  Input<Vector> control_{this, "control"};
  Output<Vector> state_{this, "state"};
};

}  // namespace sot::solver::test
