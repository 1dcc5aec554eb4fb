#include <sot/plugin.hpp>

#include "broken_entity.hpp"

SOT_PLUGIN(build_fingerprint) {
  registry.add<sot::test::BrokenEntity>("FingerprintType", "never seen");
}

// Same ABI versions, but built with other Eigen alignment (as with another -march).
extern "C" __attribute__((visibility("default"))) const SotPluginEntry* sot_plugin_entry_v1() {
  static const SotPluginEntry entry{::sot::kPluginAbiVersion, __GXX_ABI_VERSION,
                                    "build_fingerprint", &sot_plugin_register_build_fingerprint,
                                    "cxx11-abi=1 eigen=3.4.0 eigen-align=64"};
  return &entry;
}
