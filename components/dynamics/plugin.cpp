#include <sot/plugin.hpp>

#include "dynamic_entity.hpp"
#include "simbody_dynamic_entity.hpp"

SOT_PLUGIN(dynamics) {
  using sot::dynamics::Dynamic;
  using sot::dynamics::DynamicSimbody;
  registry.add<Dynamic>("Dynamic", Dynamic::kDoc, Dynamic::paramSchema());
  registry.add<DynamicSimbody>("DynamicSimbody", DynamicSimbody::kDoc, Dynamic::paramSchema());
}
