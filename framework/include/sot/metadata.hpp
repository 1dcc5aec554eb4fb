#pragma once

#include <map>
#include <string>
#include <vector>

namespace sot {

/// What an entity or a signal is for, as data for clients (viewers, dashboards, scripts): roles
/// and string properties. The framework gives them no meaning; components declare them in their
/// constructors, and docs/protocol.md lists the ones the shipped components use ("robot_model",
/// "solver", "pose", "target"...). A client that finds a role it knows can draw or drive the
/// entity without knowing its type.
struct Metadata {
  /// Each once, in declaration order.
  std::vector<std::string> roles;
  /// A property names a signal or a command of the entity, or gives a label or a meaning.
  std::map<std::string, std::string> properties;

  bool hasRole(const std::string& role) const;
  /// The property, or an empty string.
  std::string property(const std::string& key) const;
  bool empty() const { return roles.empty() && properties.empty(); }

  /// Adds a role unless present. A role or a key is lowercase letters, digits and '_', starting
  /// with a letter; anything else throws sot::Error (InvalidArgument) naming it.
  void addRole(const std::string& role);
  void setProperty(const std::string& key, std::string value);
};

}  // namespace sot
