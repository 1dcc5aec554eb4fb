#include <cstdlib>
#include <filesystem>

#include "builder.hpp"
#include "descriptor.hpp"
#include "sot/paths.hpp"

namespace sot {

namespace {

std::string defaultRoot(const DeploymentOptions& options) {
  if (!options.projectRoot.empty()) return options.projectRoot;
  if (const char* env = std::getenv("SOT_PROJECT_ROOT"); env != nullptr && *env != '\0') {
    return env;
  }
  return dataDir();
}

}  // namespace

DeploymentLoader::DeploymentLoader(Factory& factory, PluginLoader& plugins,
                                   const DeploymentOptions& options)
    : factory_(factory), plugins_(plugins), root_(defaultRoot(options)) {}

std::unique_ptr<Graph> DeploymentLoader::load(const std::string& path, const std::string* text,
                                              const std::string& baseDir) {
  deployment::Sources sources;
  deployment::Diagnostics diags;
  const deployment::Descriptor d =
      deployment::readDescriptor(path, text, baseDir, root_, sources, diags);
  if (d.incomplete) throw DeploymentError(diags.take());
  auto graph = deployment::Builder(factory_, plugins_, root_, diags).build(d);
  if (!diags.empty()) throw DeploymentError(diags.take());
  return graph;
}

std::unique_ptr<Graph> DeploymentLoader::loadFile(const std::string& path) {
  return load(path, nullptr, "");
}

std::unique_ptr<Graph> DeploymentLoader::loadText(const std::string& text, const std::string& label,
                                                  const std::string& baseDir) {
  return load(label, &text, baseDir.empty() ? root_ : baseDir);
}

std::vector<Diagnostic> DeploymentLoader::check(const std::string& path) {
  try {
    loadFile(path);
  } catch (const DeploymentError& e) {
    return e.diagnostics();
  }
  return {};
}

}  // namespace sot
