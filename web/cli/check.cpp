#include <cerrno>
#include <cstdio>
#include <cstring>
#include <nlohmann/json.hpp>
#include <sot/graph.hpp>
#include <sot/json.hpp>

#include "options.hpp"
#include "session.hpp"

namespace sot::cli {

namespace {

const char* const kCheckHelp = R"(usage: sot check DEPLOYMENT.json

Validates a deployment descriptor as `sot run` would load it (plugins loaded, entities created,
plugs, values and commands applied, the schedule compiled), then throws the graph away. Prints
every error found on stderr, one per line, as
  FILE:LINE:COL: /json/pointer: message
Exit 0 when valid, 2 when not, 64 on a wrong command line.
)";

const char* const kGraphHelp = R"(usage: sot graph DEPLOYMENT.json [--format dot|json|descriptor]

Loads a deployment without running it and prints its graph:
  dot         Graphviz (the default): entities as boxes, plugs as labelled edges
  json        {"entities": [{"name", "type"}], "edges": [{"from", "to"}]}, as graph.get returns
  descriptor  the flat descriptor that loads to the same graph (as deployment.export returns)
Exit 0 on success, 2 when the deployment does not validate, 64 on a wrong command line.
)";

/// The one positional argument of a command, or a usage error.
std::string deploymentArg(const Options& o, const char* command) {
  if (o.positional.size() != 1) {
    throw UsageError(std::string("expected one DEPLOYMENT.json (see sot ") + command + " --help)");
  }
  return o.positional.front();
}

}  // namespace

int flushed(const char* command) {
  if (std::fflush(stdout) == 0 && std::ferror(stdout) == 0) return kOk;
  std::fprintf(stderr, "sot %s: cannot write the output: %s\n", command, std::strerror(errno));
  return kFailure;
}

std::unique_ptr<Graph> Session::load(const std::string& path) {
  try {
    return loader.loadFile(path);
  } catch (const DeploymentError& e) {
    for (const auto& d : e.diagnostics()) std::fprintf(stderr, "%s\n", d.text().c_str());
  }
  return nullptr;
}

int checkCommand(const std::vector<std::string>& args) {
  try {
    const Options o = parseOptions(args, {"help"}, {});
    if (o.has("help")) {
      std::fputs(kCheckHelp, stdout);
      return kOk;
    }
    Session session;
    const std::string path = deploymentArg(o, "check");
    return session.load(path) ? kOk : kInvalidDeployment;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sot check: %s\n", e.what());
    return kUsage;
  }
}

int graphCommand(const std::vector<std::string>& args) {
  try {
    const Options o = parseOptions(args, {"help"}, {"format"});
    if (o.has("help")) {
      std::fputs(kGraphHelp, stdout);
      return kOk;
    }
    const std::string path = deploymentArg(o, "graph");
    const std::string format = o.get("format", "dot");
    if (format != "dot" && format != "json" && format != "descriptor") {
      throw UsageError("unknown --format '" + format + "' (dot, json or descriptor)");
    }
    Session session;
    auto graph = session.load(path);
    if (!graph) return kInvalidDeployment;
    if (format == "dot") std::fputs(graphToDot(graph->pool).c_str(), stdout);
    if (format == "json") std::printf("%s\n", graphToJson(graph->pool).dump(2).c_str());
    if (format == "descriptor") {
      std::fputs(exportDescriptor(*graph, session.factory).c_str(), stdout);
    }
    return flushed("graph");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sot graph: %s\n", e.what());
    return kUsage;
  }
}

}  // namespace sot::cli
