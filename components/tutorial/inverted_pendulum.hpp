#pragma once

#include <sot/entity.hpp>

#include "pendulum_model.hpp"

namespace sot::tutorial {

/// The seed's classical inverted pendulum: input `force` (on the cart), output `state`
/// (x, theta, dx, dtheta). Integrates its dynamics at every tick over the loop period, or on
/// demand with the command incr(dt).
class InvertedPendulum : public Entity {
 public:
  static constexpr const char* kDoc = "Classical inverted pendulum dynamic model";

  explicit InvertedPendulum(const std::string& name);
  static ParamSchema paramSchema();

  /// The masses and length as set now, and the current state: reloading an export resumes
  /// where the pendulum is.
  Params currentParams() const override;

  void tick(const TickContext& ctx) override;
  /// Back to the configured state.
  void reset() override;
  /// Integrates over dt at the state's next time step (upstream's incr).
  void incr(double dt);

  const PendulumParameters& parameters() const { return params_; }

 protected:
  void configure(const Params& params) override;

 private:
  void integrate(double dt, Time t);
  static double positive(const char* what, double value);

  PendulumParameters params_;
  Vector initial_ = Vector::Zero(4);
  Input<double> force_{this, "force", 0.0};
  Output<Vector> state_{this, "state", Shape{4}};
};

}  // namespace sot::tutorial
