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
    throw Error(ErrorCode::InvalidArgument, "gain has size " + std::to_string(k.size()) +
                                                " but state has size " + std::to_string(x.size()));
  }
  force = -k.dot(x);
}

}  // namespace sot::tutorial
