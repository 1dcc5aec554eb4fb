#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <string>

namespace sot::deployment {

using Variables = std::map<std::string, nlohmann::json>;

/// Replaces ${name} in the strings of a descriptor item. A string that is exactly "${name}"
/// becomes the variable's value, whatever its type; inside a longer string a variable must be a
/// string, a number or a boolean. "$${" writes a literal "${". Unknown variables are reported.
class Substituter {
 public:
  using Report = std::function<void(const std::string& pointer, const std::string& message)>;

  Substituter(const Variables& vars, Report report) : vars_(vars), report_(std::move(report)) {}

  nlohmann::json value(const nlohmann::json& v, const std::string& pointer) const;
  /// For a value that must be a string (names, signal paths); others give "".
  std::string string(const nlohmann::json& v, const std::string& pointer) const;

 private:
  nlohmann::json text(const std::string& s, const std::string& pointer) const;
  const nlohmann::json* lookup(const std::string& name, const std::string& pointer) const;

  const Variables& vars_;
  Report report_;
};

}  // namespace sot::deployment
