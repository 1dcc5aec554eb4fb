#include <algorithm>

#include "descriptor.hpp"
#include "sot/json_schema.hpp"

namespace sot {

using nlohmann::json;

namespace {

const char* const kPatchKeys[] = {"plugins", "entities", "remove",  "plugs",
                                  "set",     "evaluate", "commands"};

[[noreturn]] void fail(const JsonDocument& doc, const std::string& pointer,
                       const std::string& message) {
  const SourceLocation l = doc.locate(pointer);
  throw DeploymentError({{doc.file, l.line, l.column, pointer, message}});
}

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
    throw DeploymentError({{label, e.where().line, e.where().column, "", e.what()}});
  }
  if (!patch.value.is_object())
    fail(patch, "", "expected an object, got " + describeJson(patch.value));
  for (const auto& [key, unused] : patch.value.items()) {
    if (std::find(std::begin(kPatchKeys), std::end(kPatchKeys), key) == std::end(kPatchKeys)) {
      fail(patch, "/" + pointerToken(key),
           "unknown key \"" + key +
               "\" in a partial deployment; expected one of: plugins, entities, remove, plugs, "
               "set, evaluate, commands");
    }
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
