#include "substitute.hpp"

#include "sot/json_document.hpp"
#include "sot/json_schema.hpp"

namespace sot::deployment {

using nlohmann::json;

json Substituter::value(const json& v, const std::string& pointer) const {
  if (v.is_string()) return text(v.get<std::string>(), pointer);
  if (v.is_array()) {
    json out = json::array();
    for (std::size_t i = 0; i < v.size(); ++i) {
      out.push_back(value(v[i], pointer + "/" + std::to_string(i)));
    }
    return out;
  }
  if (v.is_object()) {
    json out = json::object();
    for (const auto& [key, item] : v.items()) {
      out[key] = value(item, pointer + "/" + pointerToken(key));
    }
    return out;
  }
  return v;
}

std::string Substituter::string(const json& v, const std::string& pointer) const {
  if (!v.is_string()) return {};
  json out = text(v.get<std::string>(), pointer);
  if (out.is_string()) return out.get<std::string>();
  report_(pointer, "expected a string, but " + v.dump() + " is " + describeJson(out));
  return {};
}

const json* Substituter::lookup(const std::string& name, const std::string& pointer) const {
  auto it = vars_.find(name);
  if (it != vars_.end()) return &it->second;
  std::string known;
  for (const auto& [k, unused] : vars_) known += (known.empty() ? "" : ", ") + k;
  report_(pointer, "unknown variable ${" + name + "}" +
                       (known.empty() ? " (none is defined here)" : " (defined: " + known + ")"));
  return nullptr;
}

json Substituter::text(const std::string& s, const std::string& pointer) const {
  if (s.find('$') == std::string::npos) return s;
  if (s.size() > 3 && s.compare(0, 2, "${") == 0 && s.back() == '}' &&
      s.find_first_of("${}", 2) == s.size() - 1) {
    const json* v = lookup(s.substr(2, s.size() - 3), pointer);
    return v ? *v : json(s);
  }
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s.compare(i, 3, "$${") == 0) {
      out += "${";
      i += 2;
    } else if (s.compare(i, 2, "${") == 0) {
      const std::size_t end = s.find('}', i + 2);
      if (end == std::string::npos) {
        report_(pointer, "unterminated ${ in " + json(s).dump());
        return s;
      }
      const json* v = lookup(s.substr(i + 2, end - i - 2), pointer);
      if (v != nullptr && v->is_string()) {
        out += v->get<std::string>();
      } else if (v != nullptr && (v->is_number() || v->is_boolean())) {
        out += v->dump();
      } else if (v != nullptr) {
        report_(pointer, "variable ${" + s.substr(i + 2, end - i - 2) + "} is " + describeJson(*v) +
                             " and cannot be part of a longer string");
      }
      i = end;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace sot::deployment
