#include <sot/plugin.hpp>

#include "broken_entity.hpp"

// Defined nowhere: a module links with it, dlopen(RTLD_NOW) must refuse it.
extern "C" int sotTestUndefinedFunction();

SOT_PLUGIN(unresolved) {
  if (sotTestUndefinedFunction() != 0) {
    registry.add<sot::test::BrokenEntity>("UnresolvedType", "never seen");
  }
}

SOT_PLUGIN_EXPORT(unresolved)
