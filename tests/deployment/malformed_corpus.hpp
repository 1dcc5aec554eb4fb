#pragma once

#include <sot/deployment.hpp>
#include <string>
#include <vector>

// The corpus of malformed deployment descriptors (tests/deployment/malformed): one case per
// NN_name.json, their auxiliary files under aux/, and expected.json, which maps every case to
// the diagnostics a user must get for it.

namespace malformed {

/// One diagnostic a case must produce.
struct Expected {
  std::string file;     ///< absolute path of the file the diagnostic is in
  std::string pointer;  ///< JSON pointer into that file
  std::string message;  ///< a fragment the message must contain
  int line = 0;
  int column = 0;
  std::string knownBug;  ///< why the program does not report it yet; empty when it must

  /// "FILE:LINE:COL: POINTER: ...MESSAGE..." for failure messages.
  std::string text() const;
};

/// The source tree: $SOT_SOURCE_DIR, else the one this test was built from.
std::string sourceDir();
/// tests/deployment/malformed in the source tree.
std::string corpusDir();
/// The path of a case, from its file name.
std::string casePath(const std::string& name);

/// A case's name as a test name: "01_trailing_comma" for "01_trailing_comma.json".
std::string testName(const std::string& caseName);

/// The file names of the cases (NN_name.json, files or not), sorted.
std::vector<std::string> caseNames();
/// The case names expected.json has an entry for, sorted.
std::vector<std::string> goldenNames();
/// The expectations of a case. Throws std::runtime_error on a malformed entry.
std::vector<Expected> expectationsOf(const std::string& name);

/// True when every expectation of the list is a known bug (the case may then even load).
bool allKnownBugs(const std::vector<Expected>& expected);

/// Whether `d` is the diagnostic `e` expects: same file, pointer, line and column, and a
/// message containing the fragment.
bool matches(const Expected& e, const sot::Diagnostic& d);

/// Checks with EXPECT that every expectation that is not a known bug is among `reported`;
/// `context` is added to failure messages. Prints a note for known bugs that no longer show.
void checkExpectations(const std::vector<Expected>& expected,
                       const std::vector<sot::Diagnostic>& reported, const std::string& context);

/// The diagnostics, one text() per line.
std::string listing(const std::vector<sot::Diagnostic>& diagnostics);

}  // namespace malformed
