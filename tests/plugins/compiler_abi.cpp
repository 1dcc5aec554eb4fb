#include <sot/plugin.hpp>

#include "broken_entity.hpp"

SOT_PLUGIN(compiler_abi) { registry.add<sot::test::BrokenEntity>("CompilerAbiType", "never seen"); }

// Right framework ABI, but claims another C++ compiler ABI (as a plugin built by another g++).
extern "C" __attribute__((visibility("default"))) const SotPluginEntry* sot_plugin_entry_v1() {
  static const SotPluginEntry entry{::sot::kPluginAbiVersion, __GXX_ABI_VERSION + 1, "compiler_abi",
                                    &sot_plugin_register_compiler_abi, SOT_BUILD_FINGERPRINT};
  return &entry;
}
