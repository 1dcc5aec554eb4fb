#pragma once

#include <mutex>
#include <string>

#include "sot/deployment.hpp"
#include "sot/runtime.hpp"

namespace sot {

/// A deployment being run: loads, replaces part of, and exports the graph of a Runtime while it
/// runs or is paused. New graphs are built and validated aside (off the loop thread) and swapped
/// in between two ticks; a descriptor that fails to load changes nothing. This is what the API's
/// deployment.load and deployment.export do.
class LiveDeployment {
 public:
  LiveDeployment(Runtime& runtime, DeploymentLoader& loader, const Factory& factory)
      : runtime_(runtime), loader_(loader), factory_(factory) {}

  /// The running graph as a flat descriptor, taken at a tick boundary.
  std::string exportDescriptor();

  /// Replaces the whole deployment with `descriptor` (JSON text; `label` names it in messages,
  /// relative paths resolve against `baseDir`). Throws DeploymentError.
  void load(const std::string& descriptor, const std::string& label, const std::string& baseDir);

  /// Applies a partial descriptor (see mergeDescriptors) to the running graph, exported at a
  /// tick boundary: entities it does not name keep their state, carried over at the swap. A
  /// value set or command called between that export and the swap is lost. Throws
  /// DeploymentError.
  void apply(const std::string& patch, const std::string& label, const std::string& baseDir);

 private:
  Runtime& runtime_;
  DeploymentLoader& loader_;
  const Factory& factory_;
  std::mutex mutex_;  ///< one load at a time; never taken by the loop thread
};

/// For each entity of `to` that `from` has too, with the same type, and that `replaced` does not
/// name: copies its stored outputs (the entity's state) from `from`. Returns how many.
std::size_t carryOverState(const Graph& from, Graph& to, const std::vector<std::string>& replaced);

}  // namespace sot
