#pragma once

#include <deque>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "sot/deployment.hpp"
#include "sot/json_document.hpp"

// The loader's internal model: a descriptor read from its files, includes, robot file and
// templates expanded, every item remembering where it came from.

namespace sot::deployment {

using nlohmann::json;

/// A file read, with the folder its relative paths resolve against.
struct SourceFile {
  JsonDocument doc;
  std::string dir;
};

/// Where an item was declared. Items made by a template are declared in the template's file
/// and instantiated at `via`.
struct Origin {
  const SourceFile* file = nullptr;
  std::string pointer;
  const SourceFile* viaFile = nullptr;
  std::string viaPointer;
  std::string viaTemplate;
};

/// Collects every problem found, each placed at a file, a line, a column and a JSON pointer.
class Diagnostics {
 public:
  void add(const Origin& at, const std::string& subPointer, const std::string& message);
  void add(const SourceFile& file, const std::string& pointer, const std::string& message);
  /// A problem with no document to point into (a file that cannot be read).
  void addRaw(Diagnostic d) { list_.push_back(std::move(d)); }
  bool empty() const { return list_.empty(); }
  /// True when a problem is already reported at that place (the schema saw it first).
  bool has(const Origin& at, const std::string& subPointer) const;
  std::size_t size() const { return list_.size(); }
  /// Every problem, in document order: files in the order they were first reported, then
  /// line and column.
  std::vector<Diagnostic> take();

 private:
  std::vector<Diagnostic> list_;
};

struct PluginDecl {
  Origin at;
  std::string name;
};
struct EntityDecl {
  Origin at;
  std::string name;
  std::string type;
  json params = json::object();
};
struct PlugDecl {
  Origin at;
  std::string from;
  std::string to;
};
struct SetDecl {
  Origin at;  ///< of the value
  std::string signal;
  json value;
};
struct CommandDecl {
  Origin at;
  std::string entity;
  std::string command;
  json args = json::array();
};
struct SignalDecl {
  Origin at;
  std::string signal;
};

/// A descriptor with includes, robot file and templates expanded.
struct Descriptor {
  std::string name;
  double period = 0.001;
  std::vector<PluginDecl> plugins;
  std::vector<EntityDecl> entities;
  std::vector<PlugDecl> plugs;
  std::vector<SetDecl> sets;
  std::vector<CommandDecl> commands;
  std::vector<SignalDecl> evaluate;
  /// Entities named but too malformed to read (already reported).
  std::set<std::string> broken;
  /// A file could not be read or parsed: what it held is unknown, so checks that depend on the
  /// whole deployment (types, plugs, the schedule) would only report its absence again.
  bool incomplete = false;
};

/// The files a descriptor was read from; they back every Origin.
struct Sources {
  std::deque<SourceFile> files;
};

/// The schema shipped with the framework (framework/schema/deployment.schema.json).
const json& descriptorSchema();

/// Reads a descriptor (from `path`, or from `text` when given) and expands it. Problems go to
/// `diags`; the result holds what could be read.
Descriptor readDescriptor(const std::string& path, const std::string* text,
                          const std::string& baseDir, const std::string& projectRoot,
                          Sources& sources, Diagnostics& diags);

/// Resolves a relative path against `dir`, then `projectRoot`; empty when neither exists.
std::string resolvePath(const std::string& path, const std::string& dir,
                        const std::string& projectRoot);

}  // namespace sot::deployment
