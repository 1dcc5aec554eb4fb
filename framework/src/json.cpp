#include "sot/json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "sot/error.hpp"
#include "sot/graph.hpp"
#include "sot/json_schema.hpp"
#include "sot/pool.hpp"

namespace sot {

using nlohmann::json;

namespace {

[[noreturn]] void bad(const std::string& what, const std::string& message) {
  throw Error(ErrorCode::InvalidArgument, what + ": " + message);
}

double number(const json& j, const std::string& what) {
  if (!j.is_number()) bad(what, "expected a number, got " + describeJson(j));
  double d = j.get<double>();
  if (!std::isfinite(d)) bad(what, "non-finite numbers are not accepted");
  return d;
}

Vector vectorFrom(const json& j, Eigen::Index size, const std::string& what) {
  if (!j.is_array()) bad(what, "expected an array of numbers, got " + describeJson(j));
  if (size >= 0 && static_cast<Eigen::Index>(j.size()) != size) {
    bad(what, "expected a vector of size " + std::to_string(size) + ", got " + describeJson(j));
  }
  Vector v(static_cast<Eigen::Index>(j.size()));
  for (std::size_t i = 0; i < j.size(); ++i) {
    v(static_cast<Eigen::Index>(i)) = number(j[i], what + "/" + std::to_string(i));
  }
  return v;
}

Matrix matrixFrom(const json& j, const Shape& shape, const std::string& what) {
  if (!j.is_array()) bad(what, "expected an array of rows, got " + describeJson(j));
  auto rows = static_cast<Eigen::Index>(j.size());
  if (shape.rows >= 0 && rows != shape.rows) {
    bad(what, "expected " + std::to_string(shape.rows) + " rows, got " + describeJson(j));
  }
  Eigen::Index cols =
      rows == 0 ? 0 : (j[0].is_array() ? static_cast<Eigen::Index>(j[0].size()) : -1);
  if (cols < 0) bad(what + "/0", "expected a row (array of numbers), got " + describeJson(j[0]));
  if (shape.cols >= 0 && rows > 0 && cols != shape.cols) {
    bad(what + "/0",
        "expected a row of " + std::to_string(shape.cols) + " numbers, got " + describeJson(j[0]));
  }
  Matrix m(rows, cols);
  for (Eigen::Index r = 0; r < rows; ++r) {
    std::string rowWhat = what + "/" + std::to_string(r);
    Vector row = vectorFrom(j[static_cast<std::size_t>(r)], cols, rowWhat);
    m.row(r) = row.transpose();
  }
  return m;
}

Homogeneous homogeneousFrom(const json& j, const std::string& what) {
  Matrix m = matrixFrom(j, Shape{4, 4}, what);
  if (m(3, 0) != 0 || m(3, 1) != 0 || m(3, 2) != 0 || m(3, 3) != 1) {
    bad(what + "/3", "the last row of a homogeneous matrix must be [0, 0, 0, 1]");
  }
  return m;
}

bool isNumberArray(const json& j) {
  if (!j.is_array()) return false;
  for (const json& x : j) {
    if (!x.is_number()) return false;
  }
  return true;
}

bool isMatrixArray(const json& j) {
  if (!j.is_array() || j.empty()) return false;
  for (const json& row : j) {
    if (!isNumberArray(row) || row.size() != j[0].size() || row.empty()) return false;
  }
  return true;
}

json number(double d) { return std::isfinite(d) ? json(d) : json(nullptr); }

/// Adds "roles" and "properties", present even when empty so that clients need no default.
void addMetadata(json& into, const Metadata& m) {
  into["roles"] = m.roles;
  into["properties"] = json::object();
  for (const auto& [key, value] : m.properties) into["properties"][key] = value;
}

}  // namespace

Value valueFromJson(const json& j, ValueType type, const Shape& shape, const std::string& what) {
  switch (type) {
    case ValueType::Bool:
      if (!j.is_boolean()) bad(what, "expected a boolean, got " + describeJson(j));
      return Value(j.get<bool>());
    case ValueType::Int:
      if (!j.is_number_integer()) bad(what, "expected an integer, got " + describeJson(j));
      if (j.is_number_unsigned() && j.get<std::uint64_t>() > INT64_MAX) {
        bad(what, "integer out of range");
      }
      return Value(j.get<std::int64_t>());
    case ValueType::Double:
      return Value(number(j, what));
    case ValueType::String:
      if (!j.is_string()) bad(what, "expected a string, got " + describeJson(j));
      return Value(j.get<std::string>());
    case ValueType::Vector:
      return Value(vectorFrom(j, shape.rows, what));
    case ValueType::Matrix:
      return Value(matrixFrom(j, shape, what));
    case ValueType::Homogeneous:
      return Value(homogeneousFrom(j, what));
    case ValueType::List: {
      if (!j.is_array()) bad(what, "expected an array, got " + describeJson(j));
      ValueList list;
      for (std::size_t i = 0; i < j.size(); ++i) {
        list.push_back(valueFromJsonGuess(j[i], what + "/" + std::to_string(i)));
      }
      return Value(std::move(list));
    }
    case ValueType::None:
      if (!j.is_null()) bad(what, "expected null, got " + describeJson(j));
      return Value();
  }
  bad(what, "unsupported type");
}

Value valueFromJsonGuess(const json& j, const std::string& what) {
  if (j.is_boolean()) return valueFromJson(j, ValueType::Bool, {}, what);
  if (j.is_number_integer()) return valueFromJson(j, ValueType::Int, {}, what);
  if (j.is_number()) return valueFromJson(j, ValueType::Double, {}, what);
  if (j.is_string()) return valueFromJson(j, ValueType::String, {}, what);
  if (isNumberArray(j)) return valueFromJson(j, ValueType::Vector, {}, what);
  if (isMatrixArray(j)) return valueFromJson(j, ValueType::Matrix, {}, what);
  if (j.is_array()) return valueFromJson(j, ValueType::List, {}, what);
  bad(what, "expected a value (boolean, number, string or array), got " + describeJson(j));
}

json valueToJson(const Value& v) {
  switch (v.type()) {
    case ValueType::None:
      return nullptr;
    case ValueType::Bool:
      return v.asBool();
    case ValueType::Int:
      return v.asInt();
    case ValueType::Double:
      return number(v.asDouble());
    case ValueType::String:
      return v.asString();
    case ValueType::Vector: {
      json out = json::array();
      for (double x : v.asVector()) out.push_back(number(x));
      return out;
    }
    case ValueType::Matrix:
    case ValueType::Homogeneous: {
      Matrix m = v.type() == ValueType::Matrix ? v.asMatrix() : Matrix(v.asHomogeneous());
      json out = json::array();
      for (Eigen::Index r = 0; r < m.rows(); ++r) {
        json row = json::array();
        for (Eigen::Index c = 0; c < m.cols(); ++c) row.push_back(number(m(r, c)));
        out.push_back(std::move(row));
      }
      return out;
    }
    case ValueType::List: {
      json out = json::array();
      for (const Value& item : v.asList()) out.push_back(valueToJson(item));
      return out;
    }
  }
  return nullptr;
}

json toJson(const EntityInfo& info) {
  json signals = json::array();
  for (const SignalInfo& s : info.signals) {
    json js = {{"name", s.name},
               {"direction", directionName(s.direction)},
               {"type", typeName(s.type)},
               {"status", statusName(s.status)}};
    if (!s.source.empty()) js["source"] = s.source;
    js["time"] = s.time == kNever ? json(nullptr) : json(s.time);
    addMetadata(js, s.metadata);
    signals.push_back(std::move(js));
  }
  json commands = json::array();
  for (const CommandInfo& c : info.commands) {
    json args = json::array();
    for (ValueType t : c.args) args.push_back(typeName(t));
    commands.push_back({{"name", c.name},
                        {"doc", c.doc},
                        {"args", args},
                        {"returns", typeName(c.returns)},
                        {"read_only", c.readOnly}});
  }
  json out = {{"name", info.name},  {"type", info.type},    {"doc", info.doc},
              {"signals", signals}, {"commands", commands}, {"fault", toJson(info.fault)}};
  addMetadata(out, info.metadata);
  if (!info.warnings.empty()) out["warnings"] = info.warnings;
  return out;
}

json toJson(const Fault& fault) {
  if (fault.empty()) return nullptr;
  return {{"code", errorCodeName(fault.code)},
          {"message", std::string(fault.message.data())},
          {"entity", fault.entity[0] != '\0' ? json(fault.entity.data()) : json(nullptr)},
          {"signal", fault.signal[0] != '\0' ? json(fault.signal.data()) : json(nullptr)},
          {"tick", fault.tick == kNever ? json(nullptr) : json(fault.tick)},
          {"text", faultText(fault)}};
}

json graphToJson(const Pool& pool) {
  json entities = json::array();
  for (const Entity* e : pool.entities()) {
    entities.push_back(
        {{"name", e->name()}, {"type", e->className()}, {"roles", e->metadata().roles}});
  }
  json edges = json::array();
  for (const GraphEdge& edge : graphEdges(pool)) {
    edges.push_back({{"from", edge.from}, {"to", edge.to}});
  }
  return {{"entities", entities}, {"edges", edges}};
}

json factoryToJson(const Factory& factory) {
  json out = json::array();
  for (const FactoryEntry& e : factory.list()) {
    out.push_back({{"type", e.type},
                   {"plugin", e.plugin},
                   {"doc", e.doc},
                   {"params", toJsonSchema(e.params)}});
  }
  return out;
}

}  // namespace sot
