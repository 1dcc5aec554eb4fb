#include <nlohmann/json.hpp>

#include "sot/json.hpp"

namespace sot {

using nlohmann::json;

namespace {

void bounds(const ParamSpec& s, json& out) {
  if (s.minimum) out["minimum"] = *s.minimum;
  if (s.exclusiveMinimum) out["exclusiveMinimum"] = *s.exclusiveMinimum;
  if (s.maximum) out["maximum"] = *s.maximum;
}

json sized(json items, int n) {
  json out = {{"type", "array"}, {"items", std::move(items)}};
  if (n >= 0) {
    out["minItems"] = n;
    out["maxItems"] = n;
  }
  return out;
}

json numbers(const ParamSpec& s) {
  json n = {{"type", "number"}};
  bounds(s, n);
  return n;
}

json specSchema(const ParamSpec& s) {
  json out;
  switch (s.type) {
    case ParamType::Bool:
      out = {{"type", "boolean"}};
      break;
    case ParamType::Int:
      out = {{"type", "integer"}};
      bounds(s, out);
      break;
    case ParamType::Double:
      out = numbers(s);
      break;
    case ParamType::String:
    case ParamType::Path:
      out = {{"type", "string"}};
      if (s.type == ParamType::Path) out["format"] = "path";
      if (s.type == ParamType::Path) out["minLength"] = 1;
      if (!s.choices.empty()) out["enum"] = s.choices;
      if (!s.pattern.empty()) out["pattern"] = s.pattern;
      break;
    case ParamType::Vector:
      out = sized(numbers(s), s.rows);
      break;
    case ParamType::Matrix:
      out = sized(sized(numbers(s), s.cols), s.rows);
      break;
    case ParamType::Homogeneous:
      out = sized(sized(numbers(s), 4), 4);
      break;
    case ParamType::StringList:
      out = {{"type", "array"}, {"items", {{"type", "string"}}}};
      break;
    case ParamType::StringMap:
      out = {{"type", "object"}, {"additionalProperties", {{"type", "string"}}}};
      break;
  }
  out["description"] = s.doc;
  out["x-sot-type"] = paramTypeName(s.type);
  if (s.defaultValue) out["default"] = valueToJson(*s.defaultValue);
  return out;
}

}  // namespace

json toJsonSchema(const ParamSchema& schema) {
  json props = json::object();
  json required = json::array();
  for (const auto& s : schema.specs()) {
    props[s.name] = specSchema(s);
    if (s.required) required.push_back(s.name);
  }
  json out = {{"type", "object"}, {"additionalProperties", false}, {"properties", props}};
  if (!required.empty()) out["required"] = required;
  return out;
}

Value paramFromJson(const ParamSpec& spec, const json& j, const std::string& what) {
  switch (spec.type) {
    case ParamType::Bool:
      return valueFromJson(j, ValueType::Bool, {}, what);
    case ParamType::Int:
      return valueFromJson(j, ValueType::Int, {}, what);
    case ParamType::Double:
      return valueFromJson(j, ValueType::Double, {}, what);
    case ParamType::String:
    case ParamType::Path:
      return valueFromJson(j, ValueType::String, {}, what);
    case ParamType::Vector:
      return valueFromJson(j, ValueType::Vector, {spec.rows, 1}, what);
    case ParamType::Matrix:
      return valueFromJson(j, ValueType::Matrix, {spec.rows, spec.cols}, what);
    case ParamType::Homogeneous:
      return valueFromJson(j, ValueType::Homogeneous, {}, what);
    case ParamType::StringList: {
      ValueList list;
      for (const auto& item : j) list.emplace_back(item.get<std::string>());
      return Value(std::move(list));
    }
    case ParamType::StringMap:
      break;
  }
  return Value();
}

json paramsToJson(const Params& params) {
  json out = json::object();
  for (const auto& [name, value] : params.values()) out[name] = valueToJson(value);
  for (const auto& [name, map] : params.stringMaps()) out[name] = map;
  return out;
}

}  // namespace sot
