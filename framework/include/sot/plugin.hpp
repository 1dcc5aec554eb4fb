#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "sot/factory.hpp"

namespace sot {

/// Bumped whenever the framework's classes change layout or meaning for plugins.
constexpr std::uint32_t kPluginAbiVersion = 2;

/// Collects what a plugin registers; nothing reaches the factory unless the whole registration
/// succeeds.
class PluginRegistrar {
 public:
  explicit PluginRegistrar(std::string plugin) : plugin_(std::move(plugin)) {}

  /// Registers entity type T, constructible from its instance name.
  /// Registers entity type T, constructible from its instance name, with the schema of its
  /// parameters (none by default: a descriptor giving it params is refused).
  template <class T>
  void add(const std::string& type, const std::string& doc, ParamSchema params = {}) {
    add(
        type, doc,
        [](const std::string& name) -> std::unique_ptr<Entity> {
          return std::make_unique<T>(name);
        },
        std::move(params));
  }
  void add(const std::string& type, const std::string& doc, Factory::Creator creator,
           ParamSchema params = {});

  const std::string& plugin() const { return plugin_; }

 private:
  friend void commitRegistrations(Factory&, PluginRegistrar&);
  struct Pending {
    std::string type;
    std::string doc;
    Factory::Creator creator;
    ParamSchema params;
  };
  std::string plugin_;
  std::vector<Pending> pending_;
};

using PluginRegisterFn = void (*)(PluginRegistrar&);

/// Runs a registration function into a staging registrar and commits it only if it neither
/// throws nor names a type twice or a type already in the factory. Throws sot::Error otherwise,
/// with the factory unchanged. Used for plugins linked statically (tests) and by the loader.
void registerPlugin(Factory& factory, const std::string& plugin, PluginRegisterFn fn);
void commitRegistrations(Factory& factory, PluginRegistrar& registrar);

}  // namespace sot

#define SOT_STRINGIFY_(x) #x
#define SOT_STRINGIFY(x) SOT_STRINGIFY_(x)
/// Build settings that change the layout of the framework's classes without changing the
/// compiler ABI: libstdc++'s string ABI, the Eigen version and its alignment (-march changes it).
#define SOT_BUILD_FINGERPRINT \
  "cxx11-abi=" SOT_STRINGIFY(_GLIBCXX_USE_CXX11_ABI) " eigen=" SOT_STRINGIFY(              \
      EIGEN_WORLD_VERSION) "." SOT_STRINGIFY(EIGEN_MAJOR_VERSION) "." SOT_STRINGIFY(         \
      EIGEN_MINOR_VERSION) " eigen-align=" SOT_STRINGIFY(EIGEN_MAX_STATIC_ALIGN_BYTES)

extern "C" {
/// The versioned entry point a plugin exports (see SOT_PLUGIN below). abiVersion comes first
/// and stays first: the loader reads it before anything else.
struct SotPluginEntry {
  std::uint32_t abiVersion;
  std::uint32_t compilerAbi;
  const char* name;
  sot::PluginRegisterFn registerFn;
  const char* build;  ///< SOT_BUILD_FINGERPRINT as the plugin saw it
};
}

#define SOT_PLUGIN_ENTRY_SYMBOL "sot_plugin_entry_v1"

/// Declares the registration function of plugin NAME (for static linking in tests).
#define SOT_PLUGIN_DECLARE(NAME) void sot_plugin_register_##NAME(::sot::PluginRegistrar& registry)

/// Defines the registration function of plugin NAME; the body receives `registry`.
#define SOT_PLUGIN(NAME)    \
  SOT_PLUGIN_DECLARE(NAME); \
  SOT_PLUGIN_DECLARE(NAME)

/// Exports the C entry point of plugin NAME. The build adds it to the shared module only, so the
/// same registration links statically into tests.
#define SOT_PLUGIN_EXPORT(NAME)                                                                   \
  SOT_PLUGIN_DECLARE(NAME);                                                                       \
  extern "C" __attribute__((visibility("default"))) const SotPluginEntry* sot_plugin_entry_v1() { \
    static const SotPluginEntry entry{::sot::kPluginAbiVersion, __GXX_ABI_VERSION, #NAME,         \
                                      &sot_plugin_register_##NAME, SOT_BUILD_FINGERPRINT};        \
    return &entry;                                                                                \
  }
