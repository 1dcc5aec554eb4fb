#pragma once

#include <sot/entity.hpp>

namespace sot::tutorial {

/// State feedback: force = -gain . state. Inputs `state` and `gain` (a row of the state's
/// size, also settable with setGain), output `force`.
class FeedbackController : public Entity {
 public:
  static constexpr const char* kDoc = "Feedback controller: force = -gain . state";

  explicit FeedbackController(const std::string& name);
  void validate(ValidationContext& ctx) const override;

 private:
  void computeForce(double& force, Time t);

  Input<Vector> state_{this, "state"};
  Input<Vector> gain_{this, "gain", Vector::Zero(4)};
  Output<double> force_{
      this, "force", [this](double& f, Time t) { computeForce(f, t); }, {&state_, &gain_}};
};

}  // namespace sot::tutorial
