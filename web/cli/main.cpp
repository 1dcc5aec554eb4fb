#include <cstdio>
#include <string>
#include <vector>

#include "options.hpp"

namespace {

const char* const kHelp = R"(usage: sot COMMAND [ARGS]

Whole-body robot control: load a deployment descriptor, run its control loop, check it, draw it.

commands:
  run DEPLOYMENT.json [--port P] [--bind ADDR] [--token T] [--paused] [--print SIGS]
                                          run in real time until interrupted (Ctrl-C), serving
                                          the API and the dashboard
  run DEPLOYMENT.json --ticks N [--print ENT.SIG[,ENT.SIG...]]
                                          batch: N ticks as fast as possible, one JSON line per
                                          tick: {"tick": k, "time": t, "values": {...}}
  check DEPLOYMENT.json                   validate only; errors as FILE:LINE:COL: /pointer: message
  graph DEPLOYMENT.json [--format dot|json|descriptor]
                                          the graph without running it
  types [--json]                          the entity types the plugins provide
  describe TYPE [--json]                  a type's params, signals and commands
  call [--url URL] [--token T] METHOD ['{params}']
                                          one JSON-RPC call to a running `sot run`
  help [COMMAND]                          this text, or a command's

`sot COMMAND --help` describes each command.

exit codes:
  0   success
  1   the command failed (a file that cannot be written, a call refused)
  2   the deployment does not validate (each error is printed on stderr)
  3   `sot run`: a fault was latched during the run (printed on stderr)
  64  the command line is wrong

environment:
  SOT_PLUGIN_PATH    colon-separated folders searched for plugins before lib/sot/plugins/
                     beside libsot
  SOT_PROJECT_ROOT   where relative paths resolve when not found beside the descriptor
                     (default: share/sot/ beside libsot's lib/, holding robots/ and deploy/)
  SOT_TOKEN          the token `sot call` sends when --token is not given
  SOT_URL            the server `sot call` calls when --url is not given
)";

constexpr int kUnknown = -1;
const char* const kCommands = "commands: run, check, graph, types, describe, call, help";

/// Runs a subcommand, or returns kUnknown.
int run(const std::string& command, const std::vector<std::string>& args) {
  if (command == "run") return sot::cli::runCommand(args);
  if (command == "check") return sot::cli::checkCommand(args);
  if (command == "graph") return sot::cli::graphCommand(args);
  if (command == "types") return sot::cli::typesCommand(args);
  if (command == "describe") return sot::cli::describeCommand(args);
  if (command == "call") return sot::cli::callCommand(args);
  return kUnknown;
}

int help(const std::string& command) {
  if (command.empty()) {
    std::fputs(kHelp, stdout);
    return sot::cli::kOk;
  }
  const int status = run(command, {"--help"});
  if (status != kUnknown) return status;
  std::fprintf(stderr, "sot help: unknown command '%s' (%s)\n", command.c_str(), kCommands);
  return sot::cli::kUsage;
}

int dispatch(std::vector<std::string> args) {
  if (args.empty()) {
    std::fputs(kHelp, stderr);
    return sot::cli::kUsage;
  }
  const std::string command = args.front();
  args.erase(args.begin());
  if (command == "--help" || command == "-h" || command == "help") {
    return help(args.empty() ? "" : args.front());
  }
  if (command == "--version") {
    std::printf("sot %s\n", SOT_VERSION);
    return sot::cli::kOk;
  }
  const int status = run(command, args);
  if (status != kUnknown) return status;
  std::fprintf(stderr, "sot: unknown command '%s' (%s)\n", command.c_str(), kCommands);
  return sot::cli::kUsage;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    return dispatch(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::exception& e) {
    // Every expected error is reported where it happens; this is the last line of defence.
    std::fprintf(stderr, "sot: internal error: %s\n", e.what());
    return sot::cli::kFailure;
  }
}
