#include <sot/plugin.hpp>

// The entry point exists but describes nothing.
extern "C" __attribute__((visibility("default"))) const SotPluginEntry* sot_plugin_entry_v1() {
  return nullptr;
}
