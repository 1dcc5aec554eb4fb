#include "feedback_controller.hpp"

#include <sot/error.hpp>

namespace sot::tutorial {

FeedbackController::FeedbackController(const std::string& name) : Entity(name) {
  addCommand("setGain", "Set the feedback gain (a vector of the state's size)",
             [this](const Vector& g) { gain_.setValue(Value(g)); });
  addCommand("getGain", "Get the feedback gain", [this] { return gain_.value(); }).setReadOnly();
}

void FeedbackController::computeForce(double& force, Time t) {
  const Vector& x = state_(t);
  const Vector& k = gain_(t);
  if (x.size() != k.size()) {
    reportFault(&gain_, ErrorCode::InvalidArgument, "size %lld, expected %lld (the size of state)",
                static_cast<long long>(k.size()), static_cast<long long>(x.size()));
    return;
  }
  force = -k.dot(x);
}

void FeedbackController::validate(ValidationContext& ctx) const {
  const Vector* x = ValidationContext::known(state_);
  const Vector* k = ValidationContext::known(gain_);
  if (x != nullptr && k != nullptr && x->size() != k->size()) {
    ctx.fail(gain_, "has size " + std::to_string(k->size()) + ", expected size " +
                        std::to_string(x->size()) + " (the size of " + state_.fullName() + ")");
  }
}

}  // namespace sot::tutorial
