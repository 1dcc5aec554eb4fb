#include <sot/plugin.hpp>

#include "broken_entity.hpp"

// A fresh type first, so that a partial commit would show in the factory.
SOT_PLUGIN(duplicate_type) {
  registry.add<sot::test::BrokenEntity>("DuplicateFirst", "must not be registered");
  registry.add<sot::test::BrokenEntity>("InvertedPendulum", "clashes with the tutorial");
  registry.add<sot::test::BrokenEntity>("DuplicateLast", "must not be registered");
}

SOT_PLUGIN_EXPORT(duplicate_type)
