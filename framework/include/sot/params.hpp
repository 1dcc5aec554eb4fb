#pragma once

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "sot/value.hpp"

// Entity parameters: what a deployment descriptor gives an entity at creation ("params"). Each
// entity type declares the schema of its parameters (types, sizes, ranges, defaults, docs); the
// loader validates a descriptor against it, fills in defaults, and hands the entity typed
// values. The same schema documents the type in factory.list and drives the dashboard's forms.

namespace sot {

enum class ParamType {
  Bool,
  Int,
  Double,
  String,
  Path,  ///< a file, resolved against the descriptor's folder, then the project root
  Vector,
  Matrix,
  Homogeneous,
  StringList,
  StringMap  ///< an object whose values are strings ({"rh": "r_wrist"})
};
const char* paramTypeName(ParamType type);

/// One parameter. Built fluently: schema.add("gain", ParamType::Double, "...").byDefault(1.0)
/// .atLeast(0.0).
struct ParamSpec {
  std::string name;
  ParamType type = ParamType::Double;
  std::string doc;
  bool required = false;
  std::optional<Value> defaultValue;
  std::optional<double> minimum;           ///< numbers, and each element of vectors/matrices
  std::optional<double> exclusiveMinimum;  ///< idem
  std::optional<double> maximum;           ///< idem
  int rows = -1;                           ///< vector size or matrix rows; -1 for any
  int cols = -1;                           ///< matrix columns; -1 for any
  std::vector<std::string> choices;        ///< allowed strings (empty: any)
  std::string pattern;                     ///< ECMAScript regex a string must match (empty: any)

  ParamSpec& mandatory() {
    required = true;
    return *this;
  }
  ParamSpec& byDefault(Value v) {
    defaultValue = std::move(v);
    return *this;
  }
  ParamSpec& atLeast(double v) {
    minimum = v;
    return *this;
  }
  ParamSpec& above(double v) {
    exclusiveMinimum = v;
    return *this;
  }
  ParamSpec& atMost(double v) {
    maximum = v;
    return *this;
  }
  ParamSpec& size(int n) {
    rows = n;
    return *this;
  }
  ParamSpec& shape(int r, int c) {
    rows = r;
    cols = c;
    return *this;
  }
  ParamSpec& oneOf(std::vector<std::string> values) {
    choices = std::move(values);
    return *this;
  }
  ParamSpec& matching(std::string regex) {
    pattern = std::move(regex);
    return *this;
  }
};

/// The parameters an entity type accepts, in declaration order. Unknown keys are refused.
class ParamSchema {
 public:
  ParamSpec& add(std::string name, ParamType type, std::string doc);
  const std::vector<ParamSpec>& specs() const { return specs_; }
  const ParamSpec* find(const std::string& name) const;
  bool empty() const { return specs_.empty(); }

 private:
  std::vector<ParamSpec> specs_;
};

/// Validated parameter values, defaults included. Paths are absolute. String lists are lists
/// of strings; string maps have their own accessor.
class Params {
 public:
  bool has(const std::string& name) const;
  /// Throws sot::Error (NotFound) naming the parameter.
  const Value& get(const std::string& name) const;
  bool getBool(const std::string& name) const { return get(name).asBool(); }
  std::int64_t getInt(const std::string& name) const { return get(name).asInt(); }
  double getDouble(const std::string& name) const { return get(name).asDouble(); }
  const std::string& getString(const std::string& name) const { return get(name).asString(); }
  const Vector& getVector(const std::string& name) const { return get(name).asVector(); }
  const Matrix& getMatrix(const std::string& name) const { return get(name).asMatrix(); }
  std::vector<std::string> getStringList(const std::string& name) const;
  const std::map<std::string, std::string>& getStringMap(const std::string& name) const;

  void set(const std::string& name, Value value);
  void setStringMap(const std::string& name, std::map<std::string, std::string> value);

  /// Every parameter by name, string maps excluded.
  const std::map<std::string, Value>& values() const { return values_; }
  const std::map<std::string, std::map<std::string, std::string>>& stringMaps() const {
    return maps_;
  }
  bool empty() const { return values_.empty() && maps_.empty(); }

 private:
  std::map<std::string, Value> values_;
  std::map<std::string, std::map<std::string, std::string>> maps_;
};

}  // namespace sot
