#pragma once

#include <memory>
#include <sot/deployment.hpp>
#include <sot/factory.hpp>
#include <sot/plugin_loader.hpp>
#include <string>

namespace sot::cli {

/// The factory and plugin loader a command loads its deployment with.
struct Session {
  Factory factory;
  PluginLoader plugins{factory};
  DeploymentLoader loader{factory, plugins};

  /// The compiled graph, or null after printing every error on stderr.
  std::unique_ptr<Graph> load(const std::string& path);
};

}  // namespace sot::cli
