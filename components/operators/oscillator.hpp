#pragma once

#include <sot/entity.hpp>

namespace sot::operators {

/// A reference that moves: sout = offset + amplitude .* sin(omega t + phase), element by
/// element, and its time derivative soutdot, at t = tick * period. With two entries a quarter
/// turn apart it draws a circle. Periodic: the tick hook writes the values of the next tick into
/// the stored outputs, so what the graph reads at tick k is the value at time k * period.
class Oscillator : public Entity {
 public:
  static constexpr const char* kDoc =
      "sout = offset + amplitude .* sin(omega t + phase) and its derivative soutdot, t = tick * "
      "period";

  explicit Oscillator(const std::string& name);
  static ParamSchema paramSchema();
  void tick(const TickContext& ctx) override;

 protected:
  void configure(const Params& params) override;

 private:
  void sample(double t, Time stamp);

  Vector amplitude_, phase_, offset_;
  double omega_ = 0.0;
  Output<Vector> sout_{this, "sout"};
  Output<Vector> soutdot_{this, "soutdot"};
};

}  // namespace sot::operators
