#include <sot/plugin.hpp>

#include "dynamic_entity.hpp"

SOT_PLUGIN(dynamics) {
  using sot::dynamics::Dynamic;
  registry.add<Dynamic>("Dynamic", Dynamic::kDoc, Dynamic::paramSchema());
}
