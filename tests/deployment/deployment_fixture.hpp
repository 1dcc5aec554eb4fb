#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sot/deployment.hpp>
#include <sot/factory.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>
#include <string>

SOT_PLUGIN_DECLARE(tutorial);

namespace sot::test {

inline std::string sourceDir() { return SOT_TEST_SOURCE_DIR; }

/// A factory with the tutorial plugin linked in, a loader rooted at the source tree, and a
/// scratch folder for descriptors written by the test.
class DeploymentTest : public ::testing::Test {
 protected:
  DeploymentTest() {
    plugins_.addStatic("tutorial", &sot_plugin_register_tutorial);
    char pattern[] = "/tmp/sot-deployment-XXXXXX";
    dir_ = ::mkdtemp(pattern);
  }
  ~DeploymentTest() override {
    std::error_code ec;
    std::filesystem::remove_all(dir_, ec);
  }

  /// Writes `text` to DIR/name (creating folders) and returns the path.
  std::string write(const std::string& name, const std::string& text) const {
    const std::filesystem::path p = std::filesystem::path(dir_) / name;
    std::filesystem::create_directories(p.parent_path());
    std::ofstream(p) << text;
    return p.string();
  }

  std::unique_ptr<Graph> loadSource(const std::string& relative) {
    return loader_.loadFile(sourceDir() + "/" + relative);
  }

  /// The diagnostics of a descriptor that must fail.
  std::vector<Diagnostic> errorsOf(const std::string& path) {
    std::vector<Diagnostic> d = loader_.check(path);
    EXPECT_FALSE(d.empty()) << path << " loaded";
    return d;
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_, DeploymentOptions{sourceDir()}};
  std::string dir_;
};

/// True when some diagnostic has this pointer and a message containing `fragment`.
inline bool hasDiagnostic(const std::vector<Diagnostic>& list, const std::string& pointer,
                          const std::string& fragment) {
  for (const auto& d : list) {
    if (d.pointer == pointer && d.message.find(fragment) != std::string::npos) return true;
  }
  return false;
}

inline std::string listed(const std::vector<Diagnostic>& list) {
  std::string out;
  for (const auto& d : list) out += d.text() + "\n";
  return out;
}

}  // namespace sot::test
