#include <sot/plugin.hpp>
#include <stdexcept>

#include "broken_entity.hpp"

SOT_PLUGIN(throws) {
  registry.add<sot::test::BrokenEntity>("ThrowsFirst", "must not be registered");
  throw std::runtime_error("broken on purpose");
}

SOT_PLUGIN_EXPORT(throws)
