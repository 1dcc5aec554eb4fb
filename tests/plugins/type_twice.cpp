#include <sot/plugin.hpp>

#include "broken_entity.hpp"

SOT_PLUGIN(type_twice) {
  registry.add<sot::test::BrokenEntity>("TwiceOther", "must not be registered");
  registry.add<sot::test::BrokenEntity>("TwiceType", "first");
  registry.add<sot::test::BrokenEntity>("TwiceType", "second");
}

SOT_PLUGIN_EXPORT(type_twice)
