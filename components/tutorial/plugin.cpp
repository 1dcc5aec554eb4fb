#include <sot/plugin.hpp>

#include "feedback_controller.hpp"
#include "inverted_pendulum.hpp"

SOT_PLUGIN(tutorial) {
  using namespace sot::tutorial;
  registry.add<InvertedPendulum>("InvertedPendulum", InvertedPendulum::kDoc,
                                 InvertedPendulum::paramSchema());
  registry.add<FeedbackController>("FeedbackController", FeedbackController::kDoc);
}
