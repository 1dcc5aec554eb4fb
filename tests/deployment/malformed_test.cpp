#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <sot/deployment.hpp>
#include <sot/factory.hpp>
#include <sot/graph.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>
#include <string>
#include <vector>

#include "malformed_corpus.hpp"

// Every malformed descriptor of the corpus, loaded in process: it must be refused with a
// DeploymentError that lists each diagnostic expected.json gives for it.

SOT_PLUGIN_DECLARE(tutorial);

namespace {

using malformed::Expected;

/// What loading a descriptor did.
struct Outcome {
  enum Kind { Refused, Loaded, OtherError } kind = Loaded;
  std::vector<sot::Diagnostic> diagnostics;
  std::string what;
};

/// Loads with a fresh factory into which the tutorial plugin is linked statically:
/// PluginLoader::addStatic records it as loaded, so "plugins": ["tutorial"] finds it.
Outcome load(const std::string& path) {
  sot::Factory factory;
  sot::PluginLoader plugins(factory);
  plugins.addStatic("tutorial", &sot_plugin_register_tutorial);
  sot::DeploymentLoader loader(factory, plugins);
  Outcome out;
  try {
    loader.loadFile(path);
    out.what = "the descriptor loaded without error";
  } catch (const sot::DeploymentError& e) {
    out.kind = Outcome::Refused;
    out.diagnostics = e.diagnostics();
    out.what = e.what();
  } catch (const std::exception& e) {
    out.kind = Outcome::OtherError;
    out.what = std::string("the loader threw something else than a DeploymentError: ") + e.what();
  }
  return out;
}

std::vector<std::string> difference(const std::vector<std::string>& a,
                                    const std::vector<std::string>& b) {
  std::vector<std::string> out;
  std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(out));
  return out;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

TEST(MalformedCorpus, HasAtLeast45CasesEachWithItsGolden) {
  const auto cases = malformed::caseNames();
  const auto goldens = malformed::goldenNames();
  EXPECT_GE(cases.size(), 45U) << "cases found in " << malformed::corpusDir();
  EXPECT_TRUE(difference(cases, goldens).empty())
      << "cases without an entry in expected.json: " << joined(difference(cases, goldens));
  EXPECT_TRUE(difference(goldens, cases).empty())
      << "entries of expected.json without a case: " << joined(difference(goldens, cases));
}

TEST(MalformedCorpus, GoldensAreWellFormed) {
  namespace fs = std::filesystem;
  for (const auto& name : malformed::goldenNames()) {
    std::vector<Expected> expected;
    ASSERT_NO_THROW(expected = malformed::expectationsOf(name));
    for (const Expected& e : expected) {
      EXPECT_TRUE(fs::exists(e.file)) << name << ": no file " << e.file;
      EXPECT_TRUE(e.pointer.empty() || e.pointer.front() == '/') << name << ": " << e.pointer;
      EXPECT_GE(e.line, 0) << name;
      EXPECT_GE(e.column, 0) << name;
    }
  }
}

// The examples load with the same set-up: a refusal below is the corpus' doing, not the
// set-up's.
TEST(MalformedCorpus, ExamplesLoadWithTheSameSetUp) {
  for (const char* example : {"deploy/pendulum.json", "deploy/two_pendulums.json"}) {
    const Outcome o = load(malformed::sourceDir() + "/" + example);
    EXPECT_EQ(o.kind, Outcome::Loaded) << example << ": " << o.what;
  }
}

class MalformedCase : public testing::TestWithParam<std::string> {};

TEST_P(MalformedCase, LoaderReportsEveryExpectedDiagnostic) {
  const std::string& name = GetParam();
  std::vector<Expected> expected;
  ASSERT_NO_THROW(expected = malformed::expectationsOf(name));
  const Outcome o = load(malformed::casePath(name));
  if (!malformed::allKnownBugs(expected)) {
    ASSERT_EQ(o.kind, Outcome::Refused) << name << ": " << o.what;
  }
  for (const sot::Diagnostic& d : o.diagnostics) {
    EXPECT_FALSE(d.file.empty()) << name << ": a diagnostic names no file: " << d.text();
    EXPECT_FALSE(d.message.empty()) << name << ": a diagnostic has no message: " << d.text();
  }
  malformed::checkExpectations(expected, o.diagnostics, name + ": " + o.what);
}

// "malformed" in every case's name, for `ctest -R malformed`.
INSTANTIATE_TEST_SUITE_P(malformed, MalformedCase, testing::ValuesIn(malformed::caseNames()),
                         [](const auto& info) { return malformed::testName(info.param); });

}  // namespace
