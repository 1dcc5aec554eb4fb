#include <cstdio>
#include <nlohmann/json.hpp>
#include <sot/json.hpp>

#include "options.hpp"
#include "session.hpp"

namespace sot::cli {

namespace {

const char* const kTypesHelp = R"(usage: sot types [--plugin NAME[,NAME...]] [--json]

Lists the entity types that plugins register, with their plugin and documentation. Loads the
named plugins, or every plugin on the search path ($SOT_PLUGIN_PATH, then lib/sot/plugins/
beside libsot).
--json prints what the API's factory.list returns: [{type, plugin, doc, params}], params as a
JSON Schema.
)";

const char* const kDescribeHelp = R"(usage: sot describe TYPE [--plugin NAME[,NAME...]] [--json]

Describes an entity type: its documentation, the params a descriptor may give it (type,
default, range), its signals and its commands (upstream's help and displaySignals).
--json prints {type, plugin, doc, params, signals, commands}.
)";

/// Loads the plugins asked for, or all those found; false after printing why one failed.
bool loadPlugins(Session& session, const Options& o, const char* command) {
  const auto names = o.has("plugin") ? splitCommas(o.get("plugin")) : session.plugins.available();
  for (const auto& name : names) {
    try {
      session.plugins.load(name);
    } catch (const Error& e) {
      std::fprintf(stderr, "sot %s: %s\n", command, e.what());
      return false;
    }
  }
  return true;
}

std::string constraint(const nlohmann::json& p) {
  std::string out;
  if (p.contains("minItems")) out += "size " + p["minItems"].dump();
  const nlohmann::json& n = p.contains("items") ? p["items"] : p;
  for (const auto& [key, op] :
       {std::pair{"minimum", ">= "}, {"exclusiveMinimum", "> "}, {"maximum", "<= "}}) {
    if (n.contains(key)) out += (out.empty() ? "" : ", ") + std::string(op) + n[key].dump();
  }
  if (p.contains("enum")) out += (out.empty() ? "one of " : ", one of ") + p["enum"].dump();
  return out;
}

/// In declaration order, which is the order the component's author chose to explain them in.
void printParams(const ParamSchema& specs, const nlohmann::json& schema) {
  if (specs.empty()) {
    std::printf("Params: none\n");
    return;
  }
  std::printf("Params:\n");
  for (const ParamSpec& spec : specs.specs()) {
    const nlohmann::json& p = schema["properties"][spec.name];
    std::printf("  %-16s %-12s default %-22s %s\n    %s\n", spec.name.c_str(),
                paramTypeName(spec.type),
                p.contains("default") ? p["default"].dump().c_str()
                : spec.required       ? "(required)"
                                      : "(none)",
                constraint(p).c_str(), spec.doc.c_str());
  }
}

}  // namespace

int typesCommand(const std::vector<std::string>& args) {
  try {
    const Options o = parseOptions(args, {"help", "json"}, {"plugin"});
    if (o.has("help")) {
      std::fputs(kTypesHelp, stdout);
      return kOk;
    }
    if (!o.positional.empty()) throw UsageError("takes no positional argument");
    Session session;
    if (!loadPlugins(session, o, "types")) return kFailure;
    if (o.has("json")) {
      std::printf("%s\n", factoryToJson(session.factory).dump(2).c_str());
    } else {
      for (const auto& e : session.factory.list()) {
        std::printf("%-24s %-12s %s\n", e.type.c_str(), e.plugin.c_str(), e.doc.c_str());
      }
    }
    return flushed("types");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sot types: %s\n", e.what());
    return kUsage;
  }
}

int describeCommand(const std::vector<std::string>& args) {
  try {
    const Options o = parseOptions(args, {"help", "json"}, {"plugin"});
    if (o.has("help")) {
      std::fputs(kDescribeHelp, stdout);
      return kOk;
    }
    if (o.positional.size() != 1) throw UsageError("expected one TYPE (see sot describe --help)");
    Session session;
    if (!loadPlugins(session, o, "describe")) return kFailure;
    const std::string& type = o.positional.front();
    std::unique_ptr<Entity> e;
    try {
      e = session.factory.create(type, type);
    } catch (const Error& err) {
      std::fprintf(stderr, "sot describe: %s\n", err.what());
      return kFailure;
    }
    const FactoryEntry& entry = session.factory.entry(type);
    const nlohmann::json params = toJsonSchema(entry.params);
    if (o.has("json")) {
      nlohmann::json j = toJson(e->describe());
      j.erase("name");
      j["plugin"] = entry.plugin;
      j["params"] = params;
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("%s (plugin %s)\n\n", type.c_str(), entry.plugin.c_str());
      printParams(entry.params, params);
      std::printf("\n%s\n%s", e->displaySignals().c_str(), e->help().c_str());
    }
    return flushed("describe");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sot describe: %s\n", e.what());
    return kUsage;
  }
}

}  // namespace sot::cli
