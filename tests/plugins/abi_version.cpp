#include <sot/plugin.hpp>

#include "broken_entity.hpp"

SOT_PLUGIN(abi_version) { registry.add<sot::test::BrokenEntity>("AbiVersionType", "never seen"); }

// Built for a framework ABI that does not exist: its classes would not match ours.
extern "C" __attribute__((visibility("default"))) const SotPluginEntry* sot_plugin_entry_v1() {
  static const SotPluginEntry entry{999, __GXX_ABI_VERSION, "abi_version",
                                    &sot_plugin_register_abi_version, SOT_BUILD_FINGERPRINT};
  return &entry;
}
