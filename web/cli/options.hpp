#pragma once

#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace sot::cli {

/// Exit codes of every subcommand (documented in `sot --help`).
enum Exit : int {
  kOk = 0,
  kFailure = 1,            ///< the run or the call failed (an I/O error)
  kInvalidDeployment = 2,  ///< the descriptor does not validate
  kFault = 3,              ///< a run during which a fault was latched
  kUsage = 64,             ///< unknown subcommand or option, missing argument
};

/// Parsed "--name value" and "--flag" options, and the positional arguments.
struct Options {
  std::vector<std::string> positional;
  std::map<std::string, std::string> values;

  bool has(const std::string& name) const { return values.count(name) != 0; }
  std::string get(const std::string& name, const std::string& fallback = "") const;
};

/// Thrown on a command line that does not parse; what() says what is wrong.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// `flags` take no value; `valued` take one ("--port 8080" or "--port=8080").
Options parseOptions(const std::vector<std::string>& args, const std::vector<std::string>& flags,
                     const std::vector<std::string>& valued);

/// "a,b,,c" -> {"a", "b", "c"}.
std::vector<std::string> splitCommas(const std::string& text);

/// Flushes stdout; kOk, or kFailure after saying on stderr that the output could not be written.
int flushed(const char* command);

int runCommand(const std::vector<std::string>& args);
int checkCommand(const std::vector<std::string>& args);
int graphCommand(const std::vector<std::string>& args);
int typesCommand(const std::vector<std::string>& args);
int describeCommand(const std::vector<std::string>& args);
int callCommand(const std::vector<std::string>& args);

}  // namespace sot::cli
