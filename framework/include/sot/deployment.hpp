#pragma once

#include <memory>
#include <string>
#include <vector>

#include "sot/error.hpp"
#include "sot/runtime.hpp"

// Deployment descriptors (docs/deployment.md): JSON files that say which plugins to load, which
// entities to create with which params, how to plug them, constant values, commands run at
// load and the loop period. The loader validates a descriptor whole, reporting every problem at
// once, and builds a Graph only when there is none.

namespace sot {

class Factory;
class PluginLoader;

/// One problem in a descriptor.
struct Diagnostic {
  std::string file;
  int line = 0;
  int column = 0;
  std::string pointer;  ///< JSON pointer into `file` ("" for the whole document)
  std::string message;

  /// "FILE:LINE:COL: /json/pointer: message"
  std::string text() const;
};

/// Every problem of a descriptor that failed to load; what() lists them, one per line.
class DeploymentError : public Error {
 public:
  explicit DeploymentError(std::vector<Diagnostic> diagnostics);
  const std::vector<Diagnostic>& diagnostics() const { return diagnostics_; }

 private:
  std::vector<Diagnostic> diagnostics_;
};

struct DeploymentOptions {
  /// Where relative paths resolve when not found beside the descriptor. Empty: the
  /// SOT_PROJECT_ROOT environment variable, else the data folder beside libsot (sot::dataDir()).
  std::string projectRoot;
};

class DeploymentLoader {
 public:
  DeploymentLoader(Factory& factory, PluginLoader& plugins, const DeploymentOptions& options = {});

  /// Reads, validates and builds a descriptor file into a compiled Graph. Throws
  /// DeploymentError listing every problem; then nothing is built (plugins loaded on the way
  /// stay loaded, as plugins always do).
  std::unique_ptr<Graph> loadFile(const std::string& path);
  /// The same for a descriptor given as text: `label` names it in messages and relative paths
  /// resolve against `baseDir`.
  std::unique_ptr<Graph> loadText(const std::string& text, const std::string& label,
                                  const std::string& baseDir);
  /// Everything loadFile checks, without keeping the graph.
  std::vector<Diagnostic> check(const std::string& path);

  const std::string& projectRoot() const { return root_; }

 private:
  std::unique_ptr<Graph> load(const std::string& path, const std::string* text,
                              const std::string& baseDir);

  Factory& factory_;
  PluginLoader& plugins_;
  std::string root_;
};

/// What an export needs of a graph, copied out of it (at a tick boundary, for a running one) so
/// that the descriptor is written off the loop thread.
struct GraphCapture {
  struct EntityState {
    std::string name;
    std::string type;
    Params params;                                         ///< currentParams()
    std::vector<std::pair<std::string, Value>> constants;  ///< signal name, value
  };
  std::string name;
  double period = 0.0;
  std::vector<EntityState> entities;
  std::vector<std::pair<std::string, std::string>> plugs;  ///< from, to
  std::vector<std::string> evaluate;
};
GraphCapture captureGraph(const Graph& graph);
/// The descriptor of a capture (see exportDescriptor); builds a fresh entity of each type to
/// leave out the constants it has by default.
std::string writeDescriptor(const GraphCapture& graph, const Factory& factory);

/// The graph as a flat descriptor (no includes, robot file or templates) that loads to the same
/// graph: plugins of the types used, entities with their current params, plugs, constant
/// values, evaluated signals and the period. Load-time commands are not replayed: entities
/// report the state they set through their params. Pretty-printed JSON text.
std::string exportDescriptor(const Graph& graph, const Factory& factory);

/// Applies a partial descriptor over a full one: its entities replace those of the same name
/// or are added, its plugs replace those into the same input, its set values and evaluated
/// signals are added, `remove` lists entities to delete. Returns the full descriptor as JSON
/// text. Throws DeploymentError on a patch that is not JSON.
std::string mergeDescriptors(const std::string& base, const std::string& patch,
                             const std::string& patchLabel);

/// The descriptor JSON Schema shipped with the framework, as text.
const std::string& deploymentSchemaText();

}  // namespace sot
