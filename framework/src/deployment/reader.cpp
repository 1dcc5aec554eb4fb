#include <cerrno>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "descriptor.hpp"
#include "sot/json_schema.hpp"
#include "substitute.hpp"

namespace sot::deployment {

namespace fs = std::filesystem;

namespace {

/// A template, as declared.
struct TemplateDef {
  const SourceFile* file;
  std::string pointer;
  const json* body;
};

enum class FileKind { Top, Include, Robot };

const char* defName(FileKind kind) {
  switch (kind) {
    case FileKind::Include:
      return "#/$defs/include";
    case FileKind::Robot:
      return "#/$defs/robot";
    default:
      return "";
  }
}

bool sameKind(const json& v, const std::string&) { return v.is_string(); }
bool sameKind(const json& v, bool) { return v.is_boolean(); }
bool sameKind(const json& v, double) { return v.is_number(); }
bool sameKind(const json& v, const json& fallback) { return v.type() == fallback.type(); }

/// j[key] when it has the kind of `fallback`, else `fallback` (the schema reports the mismatch).
template <class T>
T valueOr(const json& j, const char* key, T fallback) {
  if (!j.is_object()) return fallback;
  auto it = j.find(key);
  if (it == j.end() || !sameKind(*it, fallback)) return fallback;
  return it->template get<T>();
}

std::string canonical(const std::string& path) {
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path), ec);
  return ec ? path : p.string();
}

/// Below this, the loop would do nothing but count overruns.
constexpr double kMinPeriod = 1e-5;

class Reader {
 public:
  Reader(const std::string& root, Sources& sources, Diagnostics& diags)
      : root_(root), sources_(sources), diags_(diags) {}

  Descriptor readTop(const std::string& path, const std::string* text, const std::string& dir) {
    const SourceFile* top = text ? parse(*text, path, dir) : readFile(path, nullptr, "");
    if (top == nullptr || !validate(*top, FileKind::Top)) {
      out_.incomplete = true;
      return std::move(out_);
    }
    if (text == nullptr) stack_.push_back(canonical(path));
    const json& j = top->doc.value;
    out_.name = valueOr(j, "name", std::string());
    out_.period = valueOr(j, "period", 0.001);
    checkMinPeriod(*top, out_.period);
    if (j.contains("robot")) readRobot(*top, j["robot"]);
    // Without a period of its own, the deployment runs at its robot's, when the robot has a
    // valid one (a bad one is already reported in the robot file).
    if (auto it = vars_.find("robot.period"); it != vars_.end() && !j.contains("period")) {
      const double robotPeriod = it->second.get<double>();
      if (robotPeriod >= kMinPeriod && robotPeriod <= 1) out_.period = robotPeriod;
    }
    readFragment(*top, "");
    expandInstances();
    return std::move(out_);
  }

 private:
  const SourceFile* readFile(const std::string& path, const SourceFile* from,
                             const std::string& pointer) {
    std::error_code ec;
    const bool folder = fs::is_directory(path, ec);
    std::ifstream in(path, std::ios::binary);
    if (!in) ec = std::error_code(errno, std::generic_category());
    std::stringstream text;
    if (in && !folder) text << in.rdbuf();
    if (folder || !in || in.bad()) {
      const std::string why =
          folder ? "is a folder, not a descriptor" : "cannot be read: " + ec.message();
      out_.incomplete = true;
      if (from != nullptr) {
        diags_.add(*from, pointer, "file \"" + path + "\" " + why);
      } else {
        diags_.addRaw({path, 1, 1, "", "file " + why});
      }
      return nullptr;
    }
    return parse(text.str(), path, fs::path(path).parent_path().string());
  }

  const SourceFile* parse(const std::string& text, const std::string& label,
                          const std::string& dir) {
    try {
      sources_.files.push_back({parseJsonDocument(text, label), dir.empty() ? "." : dir});
    } catch (const JsonSyntaxError& e) {
      std::string what = e.what();
      const std::string prefix = label + ":";
      std::size_t cut = what.find(": ", prefix.size());
      const std::string message = cut == std::string::npos ? what : what.substr(cut + 2);
      diags_.addRaw({label, e.where().line, e.where().column, "", "invalid JSON: " + message});
      out_.incomplete = true;
      return nullptr;
    }
    const SourceFile& file = sources_.files.back();
    for (const auto& issue : file.doc.issues) {
      diags_.addRaw(
          {file.doc.file, issue.where.line, issue.where.column, issue.pointer, issue.message});
    }
    return &file;
  }

  bool validate(const SourceFile& file, FileKind kind) {
    const json& schema = descriptorSchema();
    const json& def = kind == FileKind::Top
                          ? schema
                          : schema.at(json::json_pointer(std::string(defName(kind)).substr(1)));
    std::vector<SchemaIssue> issues;
    bool ok = validateSchema(schema, def, file.doc.value, "", issues);
    for (const auto& i : issues) {
      std::string message = i.message;
      for (const char* key : {"name", "period", "robot"}) {
        if (kind == FileKind::Include && i.pointer == std::string("/") + key) {
          message = std::string("an included file cannot set \"") + key +
                    "\"; only the top-level descriptor does";
        }
      }
      diags_.add(file, i.pointer, message);
    }
    // A value of the wrong shape at the top makes the rest unreadable; other issues are local.
    return ok || file.doc.value.is_object();
  }

  void include(const SourceFile& from, const std::string& pointer, const std::string& path,
               FileKind kind) {
    const std::string resolved = resolvePath(path, from.dir, root_);
    if (resolved.empty()) {
      out_.incomplete = true;
      diags_.add(from, pointer,
                 "file \"" + path + "\" not found (looked in " + from.dir +
                     " and in the project root " + root_ + ")");
      return;
    }
    const std::string key = canonical(resolved);
    if (auto first = std::find(stack_.begin(), stack_.end(), key); first != stack_.end()) {
      std::string chain;
      for (auto s = first; s != stack_.end(); ++s)
        chain += fs::path(*s).filename().string() + " -> ";
      diags_.add(from, pointer, "include cycle: " + chain + fs::path(key).filename().string());
      return;
    }
    // A file included twice (a diamond) brings its content once, as a plugin loads once.
    if (!included_.insert(key).second) return;
    const SourceFile* file = readFile(resolved, &from, pointer);
    if (file == nullptr) return;
    if (!validate(*file, kind)) {
      out_.incomplete = true;
      return;
    }
    stack_.push_back(key);
    if (kind == FileKind::Robot) robotVariables(*file);
    readFragment(*file, "");
    stack_.pop_back();
  }

  void readRobot(const SourceFile& top, const json& path) {
    if (path.is_string()) include(top, "/robot", path.get<std::string>(), FileKind::Robot);
  }

  /// The schema bounds a period to (0, 1]; below kMinPeriod it is refused here.
  void checkMinPeriod(const SourceFile& file, double period) {
    if (period > 0 && period < kMinPeriod) {
      diags_.add(file, "/period",
                 "must be at least 1e-05 s (a 100 kHz loop), got " + json(period).dump());
    }
  }

  void robotVariables(const SourceFile& file) {
    const json& j = file.doc.value;
    vars_["robot.name"] = valueOr(j, "name", std::string());
    vars_["robot.dir"] = canonical(file.dir);
    vars_["robot.floating_base"] = valueOr(j, "floating_base", false);
    vars_["robot.op_points"] = valueOr(j, "op_points", json::object());
    vars_["robot.posture"] = valueOr(j, "posture", json::array());
    vars_["robot.velocity_limits"] = valueOr(j, "velocity_limits", json::object());
    // Defined only when the robot file gives a period; a bad one is reported, not hidden.
    if (auto p = j.find("period"); p != j.end() && p->is_number()) {
      checkMinPeriod(file, p->get<double>());
      vars_["robot.period"] = p->get<double>();
    }
    if (j.contains("model") && j["model"].is_string()) {
      const std::string model = resolvePath(j["model"].get<std::string>(), file.dir, root_);
      if (model.empty()) {
        diags_.add(file, "/model",
                   "file " + j["model"].dump() + " not found (looked in " + file.dir +
                       " and in the project root " + root_ + ")");
      }
      vars_["robot.model"] = model.empty() ? j["model"].get<std::string>() : canonical(model);
    }
  }

  void readFragment(const SourceFile& file, const std::string& base) {
    const json& j = file.doc.value;
    if (!j.is_object()) return;
    if (auto inc = j.find("include"); inc != j.end() && inc->is_array()) {
      for (std::size_t i = 0; i < inc->size(); ++i) {
        if ((*inc)[i].is_string()) {
          include(file, "/include/" + std::to_string(i), (*inc)[i].get<std::string>(),
                  FileKind::Include);
        }
      }
    }
    if (auto t = j.find("templates"); t != j.end() && t->is_object()) {
      for (const auto& [name, body] : t->items()) declareTemplate(file, name, body);
    }
    if (auto in = j.find("instances"); in != j.end() && in->is_array()) {
      for (std::size_t i = 0; i < in->size(); ++i) {
        pending_.push_back({&file, "/instances/" + std::to_string(i)});
      }
    }
    Origin at{&file, base, nullptr, "", ""};
    items(j, at, vars_);
  }

  void declareTemplate(const SourceFile& file, const std::string& name, const json& body) {
    const std::string pointer = "/templates/" + pointerToken(name);
    auto [it, fresh] = templates_.emplace(name, TemplateDef{&file, pointer, &body});
    if (!fresh) {
      const SourceLocation where = it->second.file->doc.locate(it->second.pointer);
      diags_.add(file, pointer,
                 "template \"" + name + "\" is already defined at " + it->second.file->doc.file +
                     ":" + std::to_string(where.line) + ":" + std::to_string(where.column));
    }
  }

  /// The entities, plugs, set, commands and evaluate lists of an object, with variables
  /// substituted.
  void items(const json& j, const Origin& base, const Variables& vars) {
    Origin where = base;
    where.pointer.clear();
    const Substituter sub(vars, [this, where](const std::string& ptr, const std::string& msg) {
      diags_.add(where, ptr, msg);
    });
    forEach(j, "plugins", base, [&](const json& v, const Origin& at) {
      if (v.is_string()) out_.plugins.push_back({at, sub.string(v, at.pointer)});
    });
    forEach(j, "entities", base, [&](const json& v, const Origin& at) { entity(sub, v, at); });
    forEach(j, "plugs", base, [&](const json& v, const Origin& at) { plug(sub, v, at); });
    forEach(j, "commands", base, [&](const json& v, const Origin& at) { command(sub, v, at); });
    forEach(j, "evaluate", base, [&](const json& v, const Origin& at) {
      const std::size_t before = diags_.size();
      std::string signal = v.is_string() ? sub.string(v, at.pointer) : std::string();
      if (v.is_string() && diags_.size() == before) out_.evaluate.push_back({at, signal});
    });
    if (auto s = j.find("set"); s != j.end() && s->is_object()) {
      for (const auto& [key, value] : s->items()) {
        Origin at = base;
        at.pointer += "/set/" + pointerToken(key);
        const std::size_t before = diags_.size();
        SetDecl d{at, sub.string(json(key), at.pointer), sub.value(value, at.pointer)};
        if (diags_.size() == before) out_.sets.push_back(std::move(d));
      }
    }
  }

  template <class F>
  static void forEach(const json& j, const char* key, const Origin& base, F&& f) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_array()) return;
    for (std::size_t i = 0; i < it->size(); ++i) {
      Origin at = base;
      at.pointer += std::string("/") + key + "/" + std::to_string(i);
      f((*it)[i], at);
    }
  }

  /// Entities whose name or type is not a string, or does not substitute, are left out (and
  /// their name remembered) so that no error follows from a name the user never wrote.
  void entity(const Substituter& sub, const json& v, const Origin& at) {
    const std::string raw = valueOr(v, "name", std::string());
    const std::size_t before = diags_.size();
    if (!v.is_object() || !v.contains("name") || !v["name"].is_string() || !v.contains("type") ||
        !v["type"].is_string()) {
      if (!raw.empty()) out_.broken.insert(raw);
      return;
    }
    const std::string& r = at.pointer;
    EntityDecl d{at, sub.string(v["name"], r + "/name"), sub.string(v["type"], r + "/type")};
    if (v.contains("params")) d.params = sub.value(v["params"], r + "/params");
    if (diags_.size() != before) {
      out_.broken.insert(d.name.empty() ? raw : d.name);
      return;
    }
    out_.entities.push_back(std::move(d));
  }

  void plug(const Substituter& sub, const json& v, const Origin& at) {
    if (!v.is_object() || !v.contains("from") || !v.contains("to")) return;
    const std::string& r = at.pointer;
    const std::size_t before = diags_.size();
    PlugDecl d{at, sub.string(v["from"], r + "/from"), sub.string(v["to"], r + "/to")};
    if (diags_.size() == before) out_.plugs.push_back(std::move(d));
  }

  void command(const Substituter& sub, const json& v, const Origin& at) {
    if (!v.is_object() || !v.contains("entity") || !v.contains("command")) return;
    const std::string& r = at.pointer;
    const std::size_t before = diags_.size();
    CommandDecl d{at, sub.string(v["entity"], r + "/entity"),
                  sub.string(v["command"], r + "/command")};
    if (v.contains("args")) d.args = sub.value(v["args"], r + "/args");
    if (diags_.size() == before && d.args.is_array()) out_.commands.push_back(std::move(d));
  }

  void expandInstances() {
    for (const auto& [file, pointer] : pending_) instantiate(*file, pointer);
  }

  void instantiate(const SourceFile& file, const std::string& pointer);
  bool bindArgs(const SourceFile& file, const std::string& pointer, const TemplateDef& def,
                const json& args, Variables& vars);

  const std::string& root_;
  Sources& sources_;
  Diagnostics& diags_;
  Descriptor out_;
  Variables vars_;
  std::vector<std::string> stack_;
  std::set<std::string> included_;
  std::map<std::string, TemplateDef> templates_;
  std::vector<std::pair<const SourceFile*, std::string>> pending_;
};

void Reader::instantiate(const SourceFile& file, const std::string& pointer) {
  const json& inst = file.doc.value.at(json::json_pointer(pointer));
  if (!inst.is_object() || !inst.contains("template") || !inst["template"].is_string()) return;
  const std::string name = inst["template"].get<std::string>();
  auto it = templates_.find(name);
  if (it == templates_.end()) {
    std::vector<std::string> known;
    for (const auto& [k, unused] : templates_) known.push_back(k);
    const std::string close = closestMatch(name, known);
    diags_.add(file, pointer + "/template",
               "unknown template \"" + name + "\"" + didYouMean(close));
    return;
  }
  Variables vars = vars_;
  // Args may use the file's own variables (a robot's posture as a posture task's target).
  const Substituter sub(vars_, [this, &file](const std::string& ptr, const std::string& msg) {
    diags_.add(file, ptr, msg);
  });
  const json args = sub.value(valueOr(inst, "args", json::object()), pointer + "/args");
  if (!it->second.body->is_object() || !bindArgs(file, pointer, it->second, args, vars)) return;
  const TemplateDef& def = it->second;
  Origin base{def.file, def.pointer, &file, pointer, name};
  items(*def.body, base, vars);
}

bool Reader::bindArgs(const SourceFile& file, const std::string& pointer, const TemplateDef& def,
                      const json& args, Variables& vars) {
  const json specs = valueOr(*def.body, "args", json::object());
  const json& inst = file.doc.value.at(json::json_pointer(pointer));
  const std::string argsPointer = inst.contains("args") ? pointer + "/args" : pointer;
  const std::size_t before = diags_.size();
  for (const auto& [key, unused] : args.items()) {
    if (!specs.contains(key)) {
      std::vector<std::string> known;
      for (const auto& [k, u] : specs.items()) known.push_back(k);
      const std::string close = closestMatch(key, known);
      diags_.add(file, pointer + "/args/" + pointerToken(key),
                 "template \"" + def.pointer.substr(11) + "\" has no arg \"" + key + "\"" +
                     didYouMean(close));
    }
  }
  for (const auto& [key, spec] : specs.items()) {
    const std::string argPointer = pointer + "/args/" + pointerToken(key);
    if (!args.contains(key)) {
      if (spec.is_object() && spec.contains("default")) {
        std::vector<SchemaIssue> issues;
        const std::string at = def.pointer + "/args/" + pointerToken(key) + "/default";
        validateSchema(spec, spec, spec["default"], at, issues);
        const Origin there{def.file, "", nullptr, "", ""};
        for (const auto& i : issues) {
          // Reported once, however many instances use the default.
          if (diags_.has(there, i.pointer)) continue;
          diags_.add(*def.file, i.pointer, i.message + " (the default does not fit its arg)");
        }
        vars[key] = spec["default"];
      } else {
        diags_.add(
            file, argsPointer,
            "missing required arg \"" + key + "\" of template \"" + def.pointer.substr(11) + "\"");
      }
      continue;
    }
    std::vector<SchemaIssue> issues;
    validateSchema(spec, spec, args[key], argPointer, issues);
    for (const auto& i : issues) diags_.add(file, i.pointer, i.message);
    json value = args[key];
    if (valueOr(spec, "format", std::string()) == "path" && value.is_string()) {
      const std::string p = resolvePath(value.get<std::string>(), file.dir, root_);
      if (p.empty()) diags_.add(file, argPointer, "file " + value.dump() + " not found");
      if (!p.empty()) value = canonical(p);
    }
    vars[key] = value;
  }
  return diags_.size() == before;
}

}  // namespace

std::string resolvePath(const std::string& path, const std::string& dir,
                        const std::string& projectRoot) {
  std::error_code ec;
  const fs::path p(path);
  if (p.is_absolute()) return fs::exists(p, ec) ? path : std::string();
  for (const auto& base : {dir, projectRoot}) {
    if (base.empty()) continue;
    const fs::path candidate = fs::path(base) / p;
    if (fs::exists(candidate, ec)) return candidate.lexically_normal().string();
  }
  return {};
}

Descriptor readDescriptor(const std::string& path, const std::string* text,
                          const std::string& baseDir, const std::string& projectRoot,
                          Sources& sources, Diagnostics& diags) {
  return Reader(projectRoot, sources, diags).readTop(path, text, baseDir);
}

}  // namespace sot::deployment
