// A corpus of malformed URDF files (malformed/NN_name.urdf), each refused by a strict
// loadUrdfFile with a sot::Error whose message holds every fragment malformed/expected.json lists
// for it. Without strict, the files whose only faults are unphysical inertias or massless moving
// links load, with every fragment in the model's warnings. An entry is
// either a list of fragments or {"fragments": [...], "known_bug": "why"}; known bugs are skipped
// with a NOTE so that the corpus documents them without failing the build.

#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <robot_model.hpp>
#include <set>
#include <sot/error.hpp>
#include <string>
#include <vector>

namespace sot::dynamics {
namespace {

namespace fs = std::filesystem;

const fs::path kDir = SOT_MALFORMED_URDF_DIR;

struct Case {
  std::string file;
  std::vector<std::string> fragments;
  std::string knownBug;  ///< empty unless the loader is known to get this case wrong
};

nlohmann::json readExpected() {
  std::ifstream in(kDir / "expected.json");
  if (!in) return nlohmann::json::object();
  return nlohmann::json::parse(in);
}

/// The .urdf files directly in the corpus folder (valid/ holds the files that must load).
std::set<std::string> corpusFiles() {
  std::set<std::string> out;
  if (!fs::is_directory(kDir)) return out;
  for (const auto& e : fs::directory_iterator(kDir)) {
    if (e.is_regular_file() && e.path().extension() == ".urdf") {
      out.insert(e.path().filename().string());
    }
  }
  return out;
}

std::vector<Case> cases() {
  std::vector<Case> out;
  const nlohmann::json expected = readExpected();
  for (const auto& [file, value] : expected.items()) {
    Case c;
    c.file = file;
    const nlohmann::json& fragments = value.is_object() ? value.at("fragments") : value;
    c.fragments = fragments.get<std::vector<std::string>>();
    if (value.is_object()) c.knownBug = value.at("known_bug").get<std::string>();
    out.push_back(c);
  }
  return out;
}

std::string caseName(const testing::TestParamInfo<Case>& info) {
  std::string name = fs::path(info.param.file).stem().string();
  std::replace_if(
      name.begin(), name.end(),
      [](char ch) { return !std::isalnum(static_cast<unsigned char>(ch)); }, '_');
  return "f" + name;
}

class MalformedUrdf : public testing::TestWithParam<Case> {};

TEST_P(MalformedUrdf, IsRefusedWithEveryExpectedFragment) {
  const Case& c = GetParam();
  if (!c.knownBug.empty()) {
    std::cout << "NOTE: " << c.file << " is a known loader bug, skipped: " << c.knownBug << "\n";
    GTEST_SKIP() << "known bug: " << c.knownBug;
  }
  const std::string path = (kDir / c.file).string();
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  ASSERT_FALSE(c.fragments.empty()) << c.file << ": an entry needs at least one fragment";
  ModelOptions strict;
  strict.strict = true;
  try {
    loadUrdfFile(path, strict);
    FAIL() << c.file << ": accepted";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument) << what;
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << "the message must start with the file: " << what;
    for (const auto& f : c.fragments) {
      EXPECT_NE(what.find(f), std::string::npos) << "missing \"" << f << "\" in:\n" << what;
    }
  }
}

TEST_P(MalformedUrdf, LoadsWithEveryFragmentAsAWarningWhenItLoadsWithoutStrict) {
  const Case& c = GetParam();
  if (!c.knownBug.empty()) GTEST_SKIP() << "known bug: " << c.knownBug;
  RobotModel m;
  try {
    m = loadUrdfFile((kDir / c.file).string());
  } catch (const Error&) {
    return;  // refused: the test above checks the message
  }
  std::string warnings;
  for (const std::string& w : m.warnings) warnings += w + "\n";
  for (const auto& f : c.fragments) {
    EXPECT_NE(warnings.find(f), std::string::npos) << "missing \"" << f << "\" in:\n" << warnings;
  }
}

INSTANTIATE_TEST_SUITE_P(Corpus, MalformedUrdf, testing::ValuesIn(cases()), caseName);

TEST(MalformedUrdfCorpus, HasAtLeastTwentyCasesEachFileWithAnEntryAndEachEntryWithAFile) {
  const std::set<std::string> files = corpusFiles();
  std::set<std::string> entries;
  for (const Case& c : cases()) entries.insert(c.file);
  EXPECT_GE(files.size(), 20u) << kDir;
  EXPECT_GE(entries.size(), 20u);
  for (const auto& f : files) EXPECT_EQ(entries.count(f), 1u) << f << " has no expected.json entry";
  for (const auto& e : entries) EXPECT_EQ(files.count(e), 1u) << e << " has no file";
}

TEST(MalformedUrdfCorpus, AModelWithMissingMeshesLoads) {
  const fs::path path = kDir / "valid" / "missing_mesh.urdf";
  ASSERT_TRUE(fs::is_regular_file(path)) << path;
  RobotModel m;
  ASSERT_NO_THROW(m = loadUrdfFile(path.string()));
  EXPECT_EQ(m.nq, 1);
  EXPECT_EQ(m.jointNames(), std::vector<std::string>{"j"});
  EXPECT_DOUBLE_EQ(m.totalMass, 2.0);
}

}  // namespace
}  // namespace sot::dynamics
