#include <algorithm>

#include "descriptor.hpp"
#include "sot/json_schema.hpp"

namespace sot {

using nlohmann::json;

namespace {

json& array(json& j, const char* key) {
  if (!j.contains(key) || !j[key].is_array()) j[key] = json::array();
  return j[key];
}

bool namesEntity(const std::string& signal, const std::string& entity) {
  return signal.compare(0, entity.size() + 1, entity + ".") == 0;
}

/// Deletes entity `name` and every plug, set value and evaluated signal that names it.
void removeEntity(json& base, const std::string& name) {
  auto& ents = array(base, "entities");
  ents.erase(std::remove_if(ents.begin(), ents.end(),
                            [&](const json& e) { return e.value("name", "") == name; }),
             ents.end());
  auto& plugs = array(base, "plugs");
  plugs.erase(std::remove_if(plugs.begin(), plugs.end(),
                             [&](const json& p) {
                               return namesEntity(p.value("from", ""), name) ||
                                      namesEntity(p.value("to", ""), name);
                             }),
              plugs.end());
  auto& eval = array(base, "evaluate");
  eval.erase(std::remove_if(eval.begin(), eval.end(),
                            [&](const json& s) { return namesEntity(s.get<std::string>(), name); }),
             eval.end());
  if (base.contains("set")) {
    for (auto it = base["set"].begin(); it != base["set"].end();) {
      it = namesEntity(it.key(), name) ? base["set"].erase(it) : std::next(it);
    }
  }
}

void mergeEntities(json& base, const json& patch) {
  for (const auto& e : patch.value("entities", json::array())) {
    const std::string name = e.value("name", "");
    auto& ents = array(base, "entities");
    auto it = std::find_if(ents.begin(), ents.end(),
                           [&](const json& b) { return b.value("name", "") == name; });
    if (it != ents.end()) {
      *it = e;
    } else {
      ents.push_back(e);
    }
  }
}

void mergePlugs(json& base, const json& patch) {
  for (const auto& p : patch.value("plugs", json::array())) {
    auto& plugs = array(base, "plugs");
    const std::string to = p.value("to", "");
    plugs.erase(std::remove_if(plugs.begin(), plugs.end(),
                               [&](const json& b) { return b.value("to", "") == to; }),
                plugs.end());
    plugs.push_back(p);
    if (base.contains("set")) base["set"].erase(to);
  }
  const json set = patch.value("set", json::object());
  for (const auto& item : set.items()) {
    const std::string& signal = item.key();
    auto& plugs = array(base, "plugs");
    plugs.erase(std::remove_if(plugs.begin(), plugs.end(),
                               [&](const json& b) { return b.value("to", "") == signal; }),
                plugs.end());
    base["set"][signal] = item.value();
  }
}

void mergeLists(json& base, const json& patch) {
  for (const char* key : {"plugins", "evaluate"}) {
    for (const auto& item : patch.value(key, json::array())) {
      auto& list = array(base, key);
      if (std::find(list.begin(), list.end(), item) == list.end()) list.push_back(item);
    }
  }
  for (const auto& c : patch.value("commands", json::array())) array(base, "commands").push_back(c);
}

}  // namespace

std::string mergeDescriptors(const std::string& baseText, const std::string& patchText,
                             const std::string& label) {
  json base = json::parse(baseText);
  JsonDocument patch;
  try {
    patch = parseJsonDocument(patchText, label);
  } catch (const JsonSyntaxError& e) {
    const std::string what = e.what();
    const std::size_t cut = what.find(": ", label.size() + 1);
    throw DeploymentError(
        {{label, e.where().line, e.where().column, "",
          "invalid JSON: " + (cut == std::string::npos ? what : what.substr(cut + 2))}});
  }
  std::vector<SchemaIssue> issues;
  const json& schema = deployment::descriptorSchema();
  validateSchema(schema, schema.at("$defs").at("patch"), patch.value, "", issues);
  if (!issues.empty() || !patch.issues.empty()) {
    std::vector<Diagnostic> list;
    for (const auto& i : patch.issues) {
      list.push_back({label, i.where.line, i.where.column, i.pointer, i.message});
    }
    for (const auto& i : issues) {
      const SourceLocation l = patch.locate(i.pointer);
      list.push_back(
          {label, l.line, l.column, i.pointer, i.message + " (in a partial deployment)"});
    }
    throw DeploymentError(std::move(list));
  }
  for (const auto& name : patch.value.value("remove", json::array())) {
    if (name.is_string()) removeEntity(base, name.get<std::string>());
  }
  mergeEntities(base, patch.value);
  mergePlugs(base, patch.value);
  mergeLists(base, patch.value);
  return base.dump(2) + "\n";
}

}  // namespace sot
