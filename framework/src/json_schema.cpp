#include "sot/json_schema.hpp"

#include <algorithm>
#include <cmath>
#include <regex>

#include "sot/json_document.hpp"

namespace sot {

using nlohmann::json;

namespace {

std::string article(const std::string& type) {
  if (type == "integer" || type == "array" || type == "object") return "an " + type;
  if (type == "null") return "null";
  return "a " + type;
}

bool hasType(const json& v, const std::string& type) {
  if (type == "object") return v.is_object();
  if (type == "array") return v.is_array();
  if (type == "string") return v.is_string();
  if (type == "boolean") return v.is_boolean();
  if (type == "null") return v.is_null();
  if (type == "number") return v.is_number();
  // As the value conversion (valueFromJson) reads it: 2 is an integer, 2.0 is not.
  if (type == "integer") return v.is_number_integer();
  return false;
}

/// Whole numbers without a fraction ("> 0", not "> 0.0"); the range test comes before the cast.
std::string number(double d) {
  if (std::isfinite(d) && std::abs(d) < 1e15 && std::trunc(d) == d) {
    return json(static_cast<std::int64_t>(d)).dump();
  }
  return json(d).dump();
}

class Validator {
 public:
  Validator(const json& root, std::vector<SchemaIssue>& out) : root_(root), out_(out) {}

  void check(const json& schema, const json& v, const std::string& ptr) {
    if (!schema.is_object()) return;
    if (auto ref = schema.find("$ref"); ref != schema.end()) {
      check(resolve(ref->get<std::string>()), v, ptr);
    }
    if (!checkType(schema, v, ptr)) return;
    checkEnum(schema, v, ptr);
    if (v.is_number()) checkNumber(schema, v.get<double>(), ptr);
    if (v.is_string()) checkString(schema, v.get<std::string>(), ptr);
    if (v.is_array()) checkArray(schema, v, ptr);
    if (v.is_object()) checkObject(schema, v, ptr);
  }

 private:
  const json& resolve(const std::string& ref) {
    static const json kEmpty = json::object();
    if (ref.rfind('#', 0) != 0) return kEmpty;
    const json::json_pointer p(ref.substr(1));
    return root_.contains(p) ? root_.at(p) : kEmpty;
  }

  void issue(const std::string& ptr, std::string message) {
    out_.push_back({ptr, std::move(message)});
  }

  bool checkType(const json& schema, const json& v, const std::string& ptr) {
    auto t = schema.find("type");
    if (t == schema.end()) return true;
    std::vector<std::string> types;
    if (t->is_string()) types.push_back(t->get<std::string>());
    if (t->is_array()) types = t->get<std::vector<std::string>>();
    for (const auto& type : types) {
      if (hasType(v, type)) return true;
    }
    std::string expected;
    for (std::size_t i = 0; i < types.size(); ++i) {
      expected += (i == 0 ? "" : (i + 1 == types.size() ? " or " : ", ")) + article(types[i]);
    }
    issue(ptr, "expected " + expected + ", got " + describeJson(v));
    return false;
  }

  void checkEnum(const json& schema, const json& v, const std::string& ptr) {
    auto e = schema.find("enum");
    if (e == schema.end() || std::find(e->begin(), e->end(), v) != e->end()) return;
    std::string list;
    for (const auto& item : *e) list += (list.empty() ? "" : ", ") + item.dump();
    issue(ptr, "expected one of " + list + ", got " + v.dump());
  }

  void checkNumber(const json& schema, double d, const std::string& ptr) {
    auto bound = [&](const char* key, const char* op, auto fails) {
      auto b = schema.find(key);
      if (b != schema.end() && b->is_number() && fails(d, b->get<double>())) {
        issue(ptr,
              std::string("must be ") + op + " " + number(b->get<double>()) + ", got " + number(d));
      }
    };
    bound("minimum", ">=", [](double x, double b) { return x < b; });
    bound("exclusiveMinimum", ">", [](double x, double b) { return x <= b; });
    bound("maximum", "<=", [](double x, double b) { return x > b; });
    bound("exclusiveMaximum", "<", [](double x, double b) { return x >= b; });
  }

  void checkString(const json& schema, const std::string& s, const std::string& ptr) {
    if (auto m = schema.find("minLength"); m != schema.end() && s.size() < m->get<std::size_t>()) {
      issue(ptr, m->get<std::size_t>() == 1 ? "must not be empty"
                                            : "expected at least " + m->dump() + " characters");
    }
    if (auto p = schema.find("pattern"); p != schema.end()) {
      std::regex re;
      try {
        re = std::regex(p->get<std::string>(), std::regex::ECMAScript);
      } catch (const std::regex_error&) {
        issue(ptr, "the schema's pattern " + p->dump() + " is not a valid regular expression");
        return;
      }
      if (!std::regex_search(s, re)) {
        std::string what = schema.value("patternDescription", "match " + p->dump());
        issue(ptr, "expected a string that " + what + ", got " + json(s).dump());
      }
    }
  }

  void checkArray(const json& schema, const json& v, const std::string& ptr) {
    const auto n = v.size();
    const auto minItems = schema.value("minItems", std::size_t{0});
    const auto maxItems = schema.value("maxItems", static_cast<std::size_t>(-1));
    if (minItems == maxItems && n != minItems) {
      issue(ptr, "expected exactly " + std::to_string(minItems) + " element(s), got " +
                     std::to_string(n));
    } else if (n < minItems) {
      issue(ptr, "expected at least " + std::to_string(minItems) + " element(s), got " +
                     std::to_string(n));
    } else if (n > maxItems) {
      issue(ptr, "expected at most " + std::to_string(maxItems) + " element(s), got " +
                     std::to_string(n));
    }
    if (schema.value("uniqueItems", false)) checkUnique(v, ptr);
    if (auto items = schema.find("items"); items != schema.end()) {
      for (std::size_t i = 0; i < n; ++i) check(*items, v[i], ptr + "/" + std::to_string(i));
    }
  }

  void checkUnique(const json& v, const std::string& ptr) {
    for (std::size_t i = 0; i < v.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j) {
        if (v[i] == v[j]) {
          issue(ptr + "/" + std::to_string(i),
                v[i].dump() + " is listed twice (first at index " + std::to_string(j) + ")");
          break;
        }
      }
    }
  }

  void checkObject(const json& schema, const json& v, const std::string& ptr) {
    static const json kNone = json::object();
    const json& props = schema.contains("properties") ? schema["properties"] : kNone;
    if (auto req = schema.find("required"); req != schema.end()) {
      for (const auto& key : *req) {
        if (!v.contains(key.get<std::string>())) {
          issue(ptr, "missing required key " + key.dump());
        }
      }
    }
    auto extra = schema.find("additionalProperties");
    for (const auto& [key, value] : v.items()) {
      const std::string child = ptr + "/" + pointerToken(key);
      if (auto p = props.find(key); p != props.end()) {
        check(*p, value, child);
      } else if (extra != schema.end() && extra->is_object()) {
        check(*extra, value, child);
      } else if (extra != schema.end() && extra->is_boolean() && !extra->get<bool>()) {
        unknownKey(props, key, child);
      }
    }
  }

  void unknownKey(const json& props, const std::string& key, const std::string& ptr) {
    std::vector<std::string> known;
    for (const auto& [k, unused] : props.items()) known.push_back(k);
    std::string message = "unknown key " + json(key).dump();
    const std::string close = closestMatch(key, known);
    message += didYouMean(close);
    std::string list;
    for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
    message += known.empty() ? "; no keys are accepted here" : "; expected one of: " + list;
    issue(ptr, message);
  }

  const json& root_;
  std::vector<SchemaIssue>& out_;
};

std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

}  // namespace

bool validateSchema(const json& root, const json& schema, const json& value,
                    const std::string& pointer, std::vector<SchemaIssue>& out) {
  const std::size_t before = out.size();
  Validator(root, out).check(schema, value, pointer);
  return out.size() == before;
}

std::string describeJson(const json& j) {
  switch (j.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return "a boolean";
    case json::value_t::string:
      return "a string";
    case json::value_t::array:
      return "an array of " + std::to_string(j.size()) + " element(s)";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_float:
      return "the number " + j.dump();
    default:
      return "the integer " + j.dump();
  }
}

std::string didYouMean(const std::string& closest) {
  return closest.empty() ? std::string() : " (did you mean " + json(closest).dump() + "?)";
}

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = 3;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(word, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

}  // namespace sot
