#include "sot/validation.hpp"

#include "sot/entity.hpp"

namespace sot {

std::string ValidationIssue::text() const {
  return (signal.empty() ? "entity " + entity : "signal " + entity + "." + signal) + ": " + message;
}

void ValidationContext::fail(const SignalBase& signal, std::string message) {
  issues_.push_back({signal.entity() != nullptr ? signal.entity()->name() : std::string(),
                     signal.name(), std::move(message)});
}

void ValidationContext::fail(const Entity& entity, std::string message) {
  issues_.push_back({entity.name(), std::string(), std::move(message)});
}

}  // namespace sot
