#include <sot/plugin.hpp>
#include <stdexcept>

// The entry point itself throws: the loader must refuse without letting the exception, whose
// code lives in this module, outlive the module.
extern "C" __attribute__((visibility("default"))) const SotPluginEntry* sot_plugin_entry_v1() {
  throw std::runtime_error("entry point exploded");
}
