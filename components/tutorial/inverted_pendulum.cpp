#include "inverted_pendulum.hpp"

#include <cmath>
#include <sot/error.hpp>

namespace sot::tutorial {

InvertedPendulum::InvertedPendulum(const std::string& name) : Entity(name) {
  state_.write(Vector::Zero(4), kNever);
  setPeriodic(true);
  evaluateEachTick(force_);
  addCommand("incr", "Integrate dynamics for time step provided as input",
             [this](double dt) { incr(positive("time step", dt)); });
  addCommand("getCartMass", "Get cart mass", [this] { return params_.cartMass; }).setReadOnly();
  addCommand("setCartMass", "Set cart mass",
             [this](double v) { params_.cartMass = positive("cart mass", v); });
  addCommand("getPendulumMass", "Get pendulum mass", [this] {
    return params_.pendulumMass;
  }).setReadOnly();
  addCommand("setPendulumMass", "Set pendulum mass",
             [this](double v) { params_.pendulumMass = positive("pendulum mass", v); });
  addCommand("getPendulumLength", "Get pendulum length", [this] {
    return params_.length;
  }).setReadOnly();
  addCommand("setPendulumLength", "Set pendulum length",
             [this](double v) { params_.length = positive("pendulum length", v); });
}

ParamSchema InvertedPendulum::paramSchema() {
  const PendulumParameters d;
  ParamSchema s;
  s.add("cart_mass", ParamType::Double, "Mass of the cart, kg").byDefault(d.cartMass).above(0);
  s.add("pendulum_mass", ParamType::Double, "Mass at the tip of the pole, kg")
      .byDefault(d.pendulumMass)
      .above(0);
  s.add("length", ParamType::Double, "Length of the pole, m").byDefault(d.length).above(0);
  s.add("state", ParamType::Vector, "Initial state (x m, theta rad, dx m/s, dtheta rad/s)")
      .byDefault(Vector(Vector::Zero(4)))
      .size(4);
  return s;
}

void InvertedPendulum::configure(const Params& params) {
  params_.cartMass = params.getDouble("cart_mass");
  params_.pendulumMass = params.getDouble("pendulum_mass");
  params_.length = params.getDouble("length");
  initial_ = params.getVector("state");
  reset();
}

void InvertedPendulum::reset() { state_.write(initial_, kNever); }

Params InvertedPendulum::currentParams() const {
  Params p;
  p.set("cart_mass", params_.cartMass);
  p.set("pendulum_mass", params_.pendulumMass);
  p.set("length", params_.length);
  p.set("state", state_.value());
  return p;
}

double InvertedPendulum::positive(const char* what, double value) {
  if (!(value > 0.0)) {
    throw Error(ErrorCode::InvalidArgument,
                std::string(what) + " must be positive, got " + toString(Value(value)));
  }
  return value;
}

void InvertedPendulum::tick(const TickContext& ctx) { integrate(ctx.period, ctx.time); }

void InvertedPendulum::incr(double dt) {
  Time t = state_.time() == kNever ? 0 : state_.time() + 1;
  integrate(dt, t);
}

void InvertedPendulum::integrate(double dt, Time t) {
  const State s = state_.value().size() == 4 ? State(state_.value()) : State::Zero();
  const double f = force_(t);
  state_.mutableValue() = pendulumStep(params_, s, f, dt);
  state_.commit(t);
}

}  // namespace sot::tutorial
