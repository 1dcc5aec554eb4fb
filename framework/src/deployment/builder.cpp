#include "builder.hpp"

#include <set>

#include "sot/json.hpp"
#include "sot/json_schema.hpp"

namespace sot::deployment {

namespace {

std::string at(const SourceFile& file, const std::string& pointer) {
  const SourceLocation l = file.doc.locate(pointer);
  return file.doc.file + ":" + std::to_string(l.line) + ":" + std::to_string(l.column);
}

std::string signalNames(const Entity& e, Direction d) {
  std::string out;
  for (const SignalBase* s : e.signals()) {
    if (s->direction() == d) out += (out.empty() ? "" : ", ") + s->name();
  }
  return out.empty() ? "none" : out;
}

/// valueFromJson reports "WHAT/deeper/pointer: message"; splits it into pointer and message.
std::pair<std::string, std::string> splitPointer(const std::string& what, const std::string& base) {
  if (what.compare(0, base.size(), base) == 0) {
    const std::size_t cut = what.find(": ", base.size());
    if (cut != std::string::npos) return {what.substr(0, cut), what.substr(cut + 2)};
  }
  return {base, what};
}

}  // namespace

std::unique_ptr<Graph> Builder::build(const Descriptor& d) {
  auto g = std::make_unique<Graph>(d.name, d.period);
  failed_ = d.broken;
  loadPlugins(d);
  createEntities(d, *g);
  resolveEntities(d, *g);
  for (const auto& p : d.plugs) plug(p, *g);
  for (const auto& s : d.sets) set(s, *g);
  for (const auto& s : d.evaluate) evaluate(s, *g);
  // Commands are checked in any case, and run only on a graph that is complete so far.
  std::vector<ValueList> args(d.commands.size());
  for (std::size_t i = 0; i < d.commands.size(); ++i) checkCommand(d.commands[i], *g, args[i]);
  if (diags_.empty()) {
    for (std::size_t i = 0; i < d.commands.size(); ++i) runCommand(d.commands[i], *g, args[i]);
  }
  // Sizes are checked on whatever was built, so that they are reported with the rest.
  validate(d, *g);
  if (diags_.empty()) compile(d, *g);
  return g;
}

void Builder::loadPlugins(const Descriptor& d) {
  for (const auto& p : d.plugins) {
    try {
      std::string name = p.name;
      if (name.find('/') != std::string::npos) {
        const std::string dir = p.at.file->dir;
        const std::string file = resolvePath(name, dir, root_);
        name = file.empty() ? name : file;
      }
      plugins_.load(name);
    } catch (const std::exception& e) {
      diags_.add(p.at, "", e.what());
    }
  }
}

void Builder::createEntities(const Descriptor& d, Graph& g) {
  for (const auto& e : d.entities) {
    auto [it, fresh] = declared_.emplace(e.name, &e);
    if (!fresh) {
      diags_.add(e.at, "/name",
                 "duplicate entity name \"" + e.name + "\" (first declared at " +
                     at(*it->second->at.file, it->second->at.pointer) + ")");
      continue;
    }
    failed_.insert(e.name);
    try {
      Pool::checkName(e.name);
    } catch (const Error& err) {
      if (!diags_.has(e.at, "/name")) diags_.add(e.at, "/name", err.what());
      continue;
    }
    if (!factory_.has(e.type)) {
      std::vector<std::string> known;
      for (const auto& t : factory_.list()) known.push_back(t.type);
      const std::string close = closestMatch(e.type, known);
      diags_.add(e.at, "/type",
                 "unknown entity type \"" + e.type + "\"" + didYouMean(close) +
                     "; is its plugin listed in \"plugins\"?");
      continue;
    }
    Params params;
    if (!readParams(e, factory_.entry(e.type), params)) continue;
    try {
      auto entity = factory_.create(e.type, e.name);
      entity->applyParams(params);
      g.pool.add(std::move(entity));
      failed_.erase(e.name);
    } catch (const std::exception& err) {
      diags_.add(e.at, "", "entity \"" + e.name + "\" (" + e.type + "): " + err.what());
    }
  }
}

void Builder::resolveEntities(const Descriptor& d, Graph& g) {
  for (const auto& e : d.entities) {
    Entity* entity = failed_.count(e.name) != 0 ? nullptr : g.pool.find(e.name);
    if (entity == nullptr) continue;
    try {
      entity->resolve();
    } catch (const std::exception& err) {
      failed_.insert(e.name);
      diags_.add(e.at, "/params", "entity \"" + e.name + "\" (" + e.type + "): " + err.what());
    }
  }
}

bool Builder::readParams(const EntityDecl& e, const FactoryEntry& type, Params& out) {
  if (!e.params.is_object()) return false;  // reported against the descriptor schema
  const nlohmann::json schema = toJsonSchema(type.params);
  std::vector<SchemaIssue> issues;
  if (!validateSchema(schema, schema, e.params, "/params", issues)) {
    for (const auto& i : issues) {
      diags_.add(e.at, i.pointer, i.message + " (in params of " + type.type + ")");
    }
    return false;
  }
  bool ok = true;
  for (const ParamSpec& spec : type.params.specs()) {
    const std::string ptr = "/params/" + pointerToken(spec.name);
    auto it = e.params.find(spec.name);
    if (it == e.params.end()) {
      if (spec.defaultValue) out.set(spec.name, *spec.defaultValue);
      continue;
    }
    if (spec.type == ParamType::StringMap) {
      out.setStringMap(spec.name, it->get<std::map<std::string, std::string>>());
      continue;
    }
    Value v;
    try {
      v = paramFromJson(spec, *it, ptr);
    } catch (const std::exception& err) {
      auto [where, message] = splitPointer(err.what(), ptr);
      diags_.add(e.at, where, message + " (in params of " + type.type + ")");
      ok = false;
      continue;
    }
    if (spec.type == ParamType::Path) {
      const std::string file = resolvePath(v.asString(), e.at.file->dir, root_);
      if (file.empty()) {
        diags_.add(e.at, ptr,
                   "file " + it->dump() + " not found (looked in " + e.at.file->dir +
                       " and in the project root " + root_ + ")");
        ok = false;
        continue;
      }
      v = Value(file);
    }
    out.set(spec.name, std::move(v));
  }
  return ok;
}

Entity* Builder::findEntity(const Graph& g, const Origin& o, const std::string& sub,
                            const std::string& name) {
  if (Entity* e = g.pool.find(name)) return e;
  if (failed_.count(name) != 0) return nullptr;
  std::vector<std::string> known;
  for (const Entity* e : g.pool.entities()) known.push_back(e->name());
  const std::string close = closestMatch(name, known);
  std::string list;
  for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
  diags_.add(o, sub,
             "unknown entity \"" + name + "\"" + didYouMean(close) +
                 "; entities: " + (list.empty() ? "none" : list));
  return nullptr;
}

SignalBase* Builder::find(const Graph& g, const Origin& o, const std::string& sub,
                          const std::string& path) {
  const std::size_t dot = path.find('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == path.size() || path[dot + 1] == '.') {
    if (!diags_.has(o, sub)) diags_.add(o, sub, "expected \"entity.signal\", got \"" + path + "\"");
    return nullptr;
  }
  Entity* e = findEntity(g, o, sub, path.substr(0, dot));
  if (e == nullptr) return nullptr;
  const std::string name = path.substr(dot + 1);
  if (SignalBase* s = e->findSignal(name)) return s;
  std::vector<std::string> known;
  for (const SignalBase* s : e->signals()) known.push_back(s->name());
  const std::string close = closestMatch(name, known);
  diags_.add(o, sub,
             "entity \"" + e->name() + "\" (" + e->className() + ") has no signal \"" + name +
                 "\"" + didYouMean(close) + "; inputs: " + signalNames(*e, Direction::In) +
                 "; outputs: " + signalNames(*e, Direction::Out));
  return nullptr;
}

void Builder::plug(const PlugDecl& p, Graph& g) {
  SignalBase* from = find(g, p.at, "/from", p.from);
  SignalBase* to = find(g, p.at, "/to", p.to);
  if (from == nullptr || to == nullptr) return;
  if (from->direction() != Direction::Out) {
    diags_.add(p.at, "/from",
               "\"" + p.from + "\" is an input; a plug comes from an output (outputs of " +
                   from->entity()->name() + ": " + signalNames(*from->entity(), Direction::Out) +
                   ")");
    return;
  }
  if (to->direction() != Direction::In) {
    diags_.add(p.at, "/to",
               "\"" + p.to + "\" is an output; a plug goes into an input (inputs of " +
                   to->entity()->name() + ": " + signalNames(*to->entity(), Direction::In) + ")");
    return;
  }
  if (auto it = pluggedInputs_.find(p.to); it != pluggedInputs_.end()) {
    diags_.add(p.at, "/to",
               "input \"" + p.to + "\" is already plugged at " +
                   at(*it->second->at.file, it->second->at.pointer));
    return;
  }
  try {
    g.pool.plug(p.from, p.to);
    pluggedInputs_.emplace(p.to, &p);
  } catch (const std::exception& e) {
    diags_.add(p.at, "", e.what());
  }
}

void Builder::set(const SetDecl& s, Graph& g) {
  SignalBase* sig = find(g, s.at, "", s.signal);
  if (sig == nullptr) return;
  if (auto [it, fresh] = setSignals_.emplace(s.signal, &s); !fresh) {
    diags_.add(s.at, "",
               "\"" + s.signal + "\" is already set at " +
                   at(*it->second->at.file, it->second->at.pointer) +
                   "; a signal takes one value (through includes and templates too)");
    return;
  }
  if (auto it = pluggedInputs_.find(s.signal); it != pluggedInputs_.end()) {
    diags_.add(s.at, "",
               "\"" + s.signal + "\" is plugged at " +
                   at(*it->second->at.file, it->second->at.pointer) +
                   "; an input is either plugged or set, not both");
    return;
  }
  try {
    sig->setValue(valueFromJson(s.value, sig->type(), sig->shape(), s.at.pointer));
  } catch (const std::exception& e) {
    failedSets_.insert(s.signal);
    auto [ptr, message] = splitPointer(e.what(), s.at.pointer);
    Origin o = s.at;
    o.pointer.clear();
    diags_.add(o, ptr, message + " (" + s.signal + " is a " + typeName(sig->type()) + ")");
  }
}

void Builder::evaluate(const SignalDecl& s, Graph& g) {
  if (SignalBase* sig = find(g, s.at, "", s.signal)) g.scheduler.addSignal(*sig);
}

bool Builder::checkCommand(const CommandDecl& c, Graph& g, ValueList& args) {
  Entity* e = findEntity(g, c.at, "/entity", c.entity);
  if (e == nullptr) return false;
  auto it = e->commands().find(c.command);
  if (it == e->commands().end()) {
    std::vector<std::string> known;
    std::string list;
    for (const auto& [name, unused] : e->commands()) {
      known.push_back(name);
      list += (list.empty() ? "" : ", ") + name;
    }
    const std::string close = closestMatch(c.command, known);
    diags_.add(c.at, "/command",
               "entity \"" + e->name() + "\" (" + e->className() + ") has no command \"" +
                   c.command + "\"" + didYouMean(close) +
                   "; commands: " + (list.empty() ? "none" : list));
    return false;
  }
  const auto& types = it->second.argTypes();
  if (c.args.size() != types.size()) {
    const bool oneArray =
        types.size() == 1 && (types[0] == ValueType::Vector || types[0] == ValueType::Matrix ||
                              types[0] == ValueType::Homogeneous);
    const std::string hint = oneArray
                                 ? std::string("; its one argument is a ") + typeName(types[0]) +
                                       ", written as one array: \"args\": [[...]]"
                                 : std::string();
    diags_.add(c.at, c.args.empty() ? "" : "/args",
               "command " + c.entity + "." + c.command + " takes " + std::to_string(types.size()) +
                   " argument(s), got " + std::to_string(c.args.size()) + hint);
    return false;
  }
  for (std::size_t i = 0; i < types.size(); ++i) {
    const std::string ptr = c.at.pointer + "/args/" + std::to_string(i);
    try {
      args.push_back(valueFromJson(c.args[i], types[i], {}, ptr));
    } catch (const std::exception& err) {
      auto [where, message] = splitPointer(err.what(), ptr);
      Origin o = c.at;
      o.pointer.clear();
      diags_.add(o, where,
                 message + " (argument " + std::to_string(i + 1) + " of " + c.entity + "." +
                     c.command + ")");
      return false;
    }
  }
  return true;
}

void Builder::runCommand(const CommandDecl& c, Graph& g, const ValueList& args) {
  try {
    g.pool.entity(c.entity).call(c.command, args);
  } catch (const std::exception& err) {
    diags_.add(c.at, "", err.what());
  }
}

void Builder::compile(const Descriptor& d, Graph& g) {
  try {
    g.scheduler.compile();
  } catch (const std::exception& e) {
    // "signal ENTITY.INPUT is not plugged...": blame the entity that owns the input.
    const std::string what = e.what();
    const std::string prefix = "signal ";
    const std::size_t dot = what.find('.');
    const std::string owner = what.rfind(prefix, 0) == 0 && dot != std::string::npos
                                  ? what.substr(prefix.size(), dot - prefix.size())
                                  : std::string();
    for (const auto& decl : d.entities) {
      if (decl.name == owner) {
        diags_.add(decl.at, "", what);
        return;
      }
    }
    diags_.addRaw({d.entities.empty() ? "" : d.entities.front().at.file->doc.file, 1, 1, "", what});
  }
}

void Builder::validate(const Descriptor& d, Graph& g) {
  for (const ValidationIssue& issue : g.scheduler.validate()) {
    const std::string path = issue.entity + "." + issue.signal;
    if (failed_.count(issue.entity) != 0 || failedSets_.count(path) != 0) continue;
    const std::string text = issue.text();
    if (auto it = setSignals_.find(path); !issue.signal.empty() && it != setSignals_.end()) {
      diags_.add(it->second->at, "", text);
    } else if (auto p = pluggedInputs_.find(path);
               !issue.signal.empty() && p != pluggedInputs_.end()) {
      diags_.add(p->second->at, "/to", text);
    } else if (auto e = declared_.find(issue.entity); e != declared_.end()) {
      diags_.add(e->second->at, "", text);
    } else {
      diags_.addRaw(
          {d.entities.empty() ? "" : d.entities.front().at.file->doc.file, 1, 1, "", text});
    }
  }
}

}  // namespace sot::deployment
