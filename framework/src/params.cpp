#include "sot/params.hpp"

#include "sot/error.hpp"

namespace sot {

const char* paramTypeName(ParamType type) {
  switch (type) {
    case ParamType::Bool:
      return "bool";
    case ParamType::Int:
      return "int";
    case ParamType::Double:
      return "double";
    case ParamType::String:
      return "string";
    case ParamType::Path:
      return "path";
    case ParamType::Vector:
      return "vector";
    case ParamType::Matrix:
      return "matrix";
    case ParamType::Homogeneous:
      return "homogeneous";
    case ParamType::StringList:
      return "string list";
    case ParamType::StringMap:
      return "string map";
  }
  return "?";
}

ParamSpec& ParamSchema::add(std::string name, ParamType type, std::string doc) {
  if (find(name) != nullptr) {
    throw Error(ErrorCode::AlreadyExists, "parameter '" + name + "' is declared twice");
  }
  ParamSpec spec;
  spec.name = std::move(name);
  spec.type = type;
  spec.doc = std::move(doc);
  specs_.push_back(std::move(spec));
  return specs_.back();
}

const ParamSpec* ParamSchema::find(const std::string& name) const {
  for (const auto& s : specs_) {
    if (s.name == name) return &s;
  }
  return nullptr;
}

bool Params::has(const std::string& name) const {
  return values_.count(name) != 0 || maps_.count(name) != 0;
}

const Value& Params::get(const std::string& name) const {
  auto it = values_.find(name);
  if (it == values_.end()) throw Error(ErrorCode::NotFound, "no parameter '" + name + "'");
  return it->second;
}

std::vector<std::string> Params::getStringList(const std::string& name) const {
  std::vector<std::string> out;
  for (const auto& v : get(name).asList()) out.push_back(v.asString());
  return out;
}

const std::map<std::string, std::string>& Params::getStringMap(const std::string& name) const {
  auto it = maps_.find(name);
  if (it == maps_.end()) throw Error(ErrorCode::NotFound, "no parameter '" + name + "'");
  return it->second;
}

void Params::set(const std::string& name, Value value) {
  maps_.erase(name);
  values_[name] = std::move(value);
}

void Params::setStringMap(const std::string& name, std::map<std::string, std::string> value) {
  values_.erase(name);
  maps_[name] = std::move(value);
}

}  // namespace sot
