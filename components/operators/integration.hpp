#pragma once

#include <sot/entity.hpp>

// The two operators with a state. Both are periodic: the state moves in their tick hook, with
// the loop's period (docs/signals.md: state belongs in tick hooks). Neither hook reads `sin`
// itself: when sin comes from a stored output that another tick hook writes (an Integrator
// after an Integrator), what a hook would read depends on which hook ran first. Each samples
// sin in a computed output evaluated at every tick, before any hook runs, and the hook uses
// that sample.

namespace sot::operators {

/// sout += period * sin at every tick (explicit Euler), from `initial`. sout is a stored output
/// written by the tick hook: what reads it at tick k sees initial + period * (sin(0) + ... +
/// sin(k-1)), so an Integrator closes a loop without a cycle, as a device does.
/// `derivativesout` is sin as sampled at the tick (upstream's name: the derivative of sout).
/// Upstream's IntegratorEuler integrated a transfer function N(s)/D(s) set by coefficient
/// commands, at a sampling period set by command; this keeps its pure integrator 1/s at the
/// loop period.
class Integrator : public Entity {
 public:
  static constexpr const char* kDoc =
      "Integrates sin over the ticks with the loop period (explicit Euler): sout(k+1) = sout(k) "
      "+ period * sin(k), sout(0) = initial";

  explicit Integrator(const std::string& name);
  static ParamSchema paramSchema();
  /// The current state as `initial`: reloading an export resumes where the integral is.
  Params currentParams() const override;
  void tick(const TickContext& ctx) override;
  /// Back to `initial`.
  void reset() override;

 protected:
  void configure(const Params& params) override;

 private:
  Vector initial_;  ///< as configured; empty: zero of sin's size at the first tick
  Input<Vector> sin_{this, "sin"};
  Output<Vector> sout_{this, "sout"};
  Output<Vector> derivative_{
      this, "derivativesout", [this](Vector& y, Time t) { y = sin_(t); }, {&sin_}};
};

/// sout = (sin(k) - sin(k-1)) / period at tick k, and zero (of sin's size) until a tick hook
/// has recorded a previous value: the first tick outputs zero. `sample` is sin at this tick;
/// the tick hook copies it into the stored output `memory` (upstream's member of that name);
/// sout is computed from both, with no delay. Upstream divided by an input `dt` (default 1);
/// this uses the loop period.
class Derivator : public Entity {
 public:
  static constexpr const char* kDoc =
      "Finite difference of sin over the loop period: sout(k) = (sin(k) - sin(k-1)) / period, "
      "zero at the first tick";

  explicit Derivator(const std::string& name);
  void tick(const TickContext& ctx) override;
  /// Forgets the previous sample: the next tick outputs zero again.
  void reset() override;

 private:
  void derivative(Vector& y, Time t);

  /// The period of the tick that wrote memory. Written with memory, whose version tells sout.
  double period_ = 0.0;
  Input<Vector> sin_{this, "sin"};
  Output<Vector> sample_{this, "sample", [this](Vector& y, Time t) { y = sin_(t); }, {&sin_}};
  Output<Vector> memory_{this, "memory"};
  Output<Vector> sout_{
      this, "sout", [this](Vector& y, Time t) { derivative(y, t); }, {&sample_, &memory_}};
};

}  // namespace sot::operators
