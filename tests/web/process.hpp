#pragma once

#include <string>
#include <vector>

namespace sot::test {

struct ProcessResult {
  int exitCode = -1;  ///< -1 when killed by a signal
  std::string out;
  std::string err;
};

/// Runs `program` with `args` (no shell) in `dir`, collecting its output.
ProcessResult runProcess(const std::string& program, const std::vector<std::string>& args,
                         const std::string& dir = "");

}  // namespace sot::test
