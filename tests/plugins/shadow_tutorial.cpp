#include <sot/plugin.hpp>

#include "broken_entity.hpp"

// Installed as sot_tutorial.so in another folder: proves which folder the loader searched first.
SOT_PLUGIN(shadow_tutorial) {
  registry.add<sot::test::BrokenEntity>("ShadowType", "from the shadowing folder");
}

SOT_PLUGIN_EXPORT(shadow_tutorial)
