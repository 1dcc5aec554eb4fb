#include <sot/plugin.hpp>

#include "broken_entity.hpp"

SOT_PLUGIN(throws_non_standard) {
  registry.add<sot::test::BrokenEntity>("NonStandardFirst", "must not be registered");
  throw 42;
}

SOT_PLUGIN_EXPORT(throws_non_standard)
