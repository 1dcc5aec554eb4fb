#include "integration.hpp"

#include <sot/error.hpp>
#include <string>

#include "checks.hpp"

namespace sot::operators {

// --- Integrator ---------------------------------------------------------------------------------

Integrator::Integrator(const std::string& name) : Entity(name) {
  sout_.write(Vector(), kNever);
  setPeriodic(true);
  evaluateEachTick(derivative_);
  addCommand("reset", "Set the integral sout to the argument",
             [this](const Vector& v) { sout_.write(v, sout_.time()); });
}

ParamSchema Integrator::paramSchema() {
  ParamSchema s;
  s.add("initial", ParamType::Vector,
        "Initial value of sout (default: zero, of the size of sin at the first tick)");
  return s;
}

void Integrator::configure(const Params& params) {
  initial_ = params.has("initial") ? params.getVector("initial") : Vector();
  reset();
}

void Integrator::reset() { sout_.write(initial_, kNever); }

Params Integrator::currentParams() const {
  Params p;
  if (sout_.value().size() > 0) p.set("initial", sout_.value());
  return p;
}

void Integrator::tick(const TickContext& ctx) {
  const Vector& x = derivative_.value();
  Vector& s = sout_.mutableValue();
  if (s.size() == 0) s.setZero(x.size());  // no initial value: the first tick sizes it
  if (s.size() != x.size()) {
    reportFault(&sin_, ErrorCode::InvalidArgument, "size %lld, expected %lld (the size of sout)",
                static_cast<long long>(x.size()), static_cast<long long>(s.size()));
    return;
  }
  s += ctx.period * x;
  sout_.commit(ctx.time);
}

// --- Derivator ----------------------------------------------------------------------------------

Derivator::Derivator(const std::string& name) : Entity(name) {
  setPeriodic(true);
  evaluateEachTick(sample_);
}

void Derivator::reset() {
  memory_.write(Vector(), kNever);
  period_ = 0.0;
}

void Derivator::tick(const TickContext& ctx) {
  memory_.mutableValue() = sample_.value();
  period_ = ctx.period;
  memory_.commit(ctx.time);
}

void Derivator::derivative(Vector& y, Time t) {
  const Vector& x = sample_(t);
  if (memory_.time() == kNever) {
    y.setZero(x.size());
    return;
  }
  const Vector& previous = memory_.value();
  if (previous.size() != x.size()) {
    reportFault(&sin_, ErrorCode::InvalidArgument,
                "size %lld, expected %lld (its size at the previous tick)",
                static_cast<long long>(x.size()), static_cast<long long>(previous.size()));
    return;
  }
  y = (x - previous) / period_;
}

}  // namespace sot::operators
