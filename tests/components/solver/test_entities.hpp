#pragma once

#include <cmath>
#include <sot/entity.hpp>
#include <sot/plugin.hpp>

// Test-local entities for the SOT: tasks fed by constants and a robot that integrates the
// control. Registered as the plugin "solvertest".

namespace sot::solver::test {

/// jacobian = J, task = b (1 + swing sin(0.05 t)): a level J qdot = task whose target can move.
class TestTask : public Entity {
 public:
  explicit TestTask(const std::string& name) : Entity(name) {}

 private:
  Input<Matrix> J_{this, "J"};
  Input<Vector> b_{this, "b"};
  Input<double> swing_{this, "swing", 0.0};
  Output<Matrix> jacobian_{this, "jacobian", [this](Matrix& m, Time t) { m = J_(t); }, {&J_}};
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
