#pragma once

#include <string>
#include <vector>

#include "sot/factory.hpp"
#include "sot/plugin.hpp"

struct SotPluginEntry;

namespace sot {

/// Loads plugins (shared libraries) into a factory. A refused plugin leaves the factory and the
/// process as they were. Loaded plugins stay mapped until the process ends: their code backs
/// every entity they create.
class PluginLoader {
 public:
  /// The default search path: $SOT_PLUGIN_PATH (colon-separated) first, then defaultPluginDir().
  explicit PluginLoader(Factory& factory);

  const std::vector<std::string>& searchPath() const { return path_; }
  void setSearchPath(std::vector<std::string> path) { path_ = std::move(path); }
  void prependSearchPath(const std::string& dir) { path_.insert(path_.begin(), dir); }

  /// `plugin` is a name ("tutorial" -> sot_tutorial.so on the search path) or a path to a file.
  /// Loading a plugin twice is a no-op. Returns the plugin's name. Throws sot::Error
  /// (PluginError) saying what is wrong: file not found, not a shared library, missing entry
  /// point, ABI mismatch, a type already registered, a registration that throws.
  std::string load(const std::string& plugin);

  /// Registers a plugin linked into the executable (tests, static builds) and records it as
  /// loaded, so that a descriptor naming it finds it without a shared library.
  void addStatic(const std::string& name, PluginRegisterFn fn);

  /// Names of the plugins found on the search path (sot_NAME.so gives NAME), sorted.
  std::vector<std::string> available() const;

  /// Names of the plugins loaded so far.
  std::vector<std::string> loaded() const;
  /// The file a plugin name resolves to on the search path, as a canonical path (empty if none).
  std::string find(const std::string& plugin) const;

 private:
  static const SotPluginEntry* entryOf(void* handle, const std::string& file);

  struct Loaded {
    std::string name;
    std::string file;
  };
  Factory& factory_;
  std::vector<std::string> path_;
  std::vector<Loaded> loaded_;
};

/// The plugin folder found relative to libsot's own file (lib/sot/plugins/ beside lib/libsot.so,
/// in the build tree as in an install prefix; see sot/paths.hpp); empty if it cannot be told.
const char* defaultPluginDir();

}  // namespace sot
