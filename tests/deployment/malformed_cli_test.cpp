#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>
#include <regex>
#include <sot/deployment.hpp>
#include <string>
#include <vector>

#include "malformed_corpus.hpp"

// `sot check` on every malformed descriptor of the corpus: exit code 2, and on stderr one line
// FILE:LINE:COL: POINTER: MESSAGE per error, among them each one expected.json gives.

#ifndef SOT_MALFORMED_SOT
#error "SOT_MALFORMED_SOT must name the sot executable"
#endif

extern char** environ;  // the environment the child inherits

namespace {

struct ProcessResult {
  int exitCode = -1;  ///< the exit status, or 128 + the signal that ended the process
  std::string out;
  std::string err;
};

/// Reads both pipes until the child closes them.
void drain(int outFd, int errFd, ProcessResult& result) {
  std::array<pollfd, 2> fds{{{outFd, POLLIN, 0}, {errFd, POLLIN, 0}}};
  std::array<std::string*, 2> sinks{&result.out, &result.err};
  int open = 2;
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      return;
    }
    for (std::size_t i = 0; i < fds.size(); ++i) {
      if (fds[i].fd < 0 || fds[i].revents == 0) continue;
      std::array<char, 4096> buffer{};
      const ssize_t n = ::read(fds[i].fd, buffer.data(), buffer.size());
      if (n > 0) {
        sinks[i]->append(buffer.data(), static_cast<std::size_t>(n));
      } else if (n == 0 || errno != EINTR) {
        fds[i].fd = -1;
        --open;
      }
    }
  }
}

/// Runs a program without a shell: argv[0] is its path. Its stdout and stderr are captured.
ProcessResult run(const std::vector<std::string>& argv) {
  ProcessResult result;
  std::array<int, 2> out{-1, -1};
  std::array<int, 2> err{-1, -1};
  if (::pipe2(out.data(), O_CLOEXEC) != 0 || ::pipe2(err.data(), O_CLOEXEC) != 0) {
    result.err = std::string("pipe: ") + std::strerror(errno);
    return result;
  }
  posix_spawn_file_actions_t actions;
  ::posix_spawn_file_actions_init(&actions);
  ::posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  ::posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
  std::vector<char*> args;
  args.reserve(argv.size() + 1);
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int spawned =
      ::posix_spawn(&pid, argv.front().c_str(), &actions, nullptr, args.data(), environ);
  ::posix_spawn_file_actions_destroy(&actions);
  ::close(out[1]);
  ::close(err[1]);
  if (spawned == 0) drain(out[0], err[0], result);
  ::close(out[0]);
  ::close(err[0]);
  if (spawned != 0) {
    result.err = "cannot run " + argv.front() + ": " + std::strerror(spawned);
    return result;
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status)) result.exitCode = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.exitCode = 128 + WTERMSIG(status);
  return result;
}

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string::npos) end = text.size();
    out.push_back(text.substr(start, end - start));
    start = end + 1;
  }
  return out;
}

/// Reads "FILE:LINE:COL: POINTER: MESSAGE" (POINTER starting with '/'; the root, "", is
/// written "/").
bool parseLine(const std::string& line, sot::Diagnostic& d) {
  static const std::regex kLine("^(.+?):([0-9]+):([0-9]+): (|/.*?): (.+)$");
  std::smatch m;
  if (!std::regex_match(line, m, kLine)) return false;
  d.file = m[1];
  d.line = std::stoi(m[2]);
  d.column = std::stoi(m[3]);
  d.pointer = m[4] == "/" ? std::string() : std::string(m[4]);
  d.message = m[5];
  return true;
}

ProcessResult sotCheck(const std::string& path) { return run({SOT_MALFORMED_SOT, "check", path}); }

class SotCheckCase : public testing::TestWithParam<std::string> {};

TEST_P(SotCheckCase, ReportsEveryExpectedDiagnosticOnStderr) {
  const std::string& name = GetParam();
  std::vector<malformed::Expected> expected;
  ASSERT_NO_THROW(expected = malformed::expectationsOf(name));
  const ProcessResult r = sotCheck(malformed::casePath(name));
  const bool strict = !malformed::allKnownBugs(expected);
  if (strict) {
    EXPECT_EQ(r.exitCode, 2) << name << ", stderr:\n" << r.err;
  }
  std::vector<sot::Diagnostic> reported;
  for (const std::string& line : lines(r.err)) {
    sot::Diagnostic d;
    if (parseLine(line, d)) {
      reported.push_back(d);
    } else if (strict) {
      ADD_FAILURE() << name
                    << ": stderr line not of the form FILE:LINE:COL: POINTER: MESSAGE: " << line;
    }
  }
  if (strict) {
    EXPECT_FALSE(reported.empty()) << name << ": nothing reported";
  }
  malformed::checkExpectations(expected, reported, name + ", sot check stderr:\n" + r.err);
}

// "malformed" in every case's name, for `ctest -R malformed`.
INSTANTIATE_TEST_SUITE_P(malformed, SotCheckCase, testing::ValuesIn(malformed::caseNames()),
                         [](const auto& info) { return malformed::testName(info.param); });

TEST(MalformedSotCheck, AcceptsTheExamplesSilently) {
  for (const char* example : {"deploy/pendulum.json", "deploy/two_pendulums.json"}) {
    const ProcessResult r = sotCheck(malformed::sourceDir() + "/" + example);
    EXPECT_EQ(r.exitCode, 0) << example << ", stderr:\n" << r.err;
    EXPECT_EQ(r.err, "") << example;
  }
}

TEST(MalformedSotCheck, RunsTheBinaryBuiltWithTheTests) {
  const ProcessResult r = run({SOT_MALFORMED_SOT, "--version"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.out.rfind("sot ", 0), 0U) << r.out;
}

}  // namespace
