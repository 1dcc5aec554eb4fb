#include <sot/plugin.hpp>

#include "sot_entity.hpp"

SOT_PLUGIN(solver) {
  using sot::solver::Sot;
  registry.add<Sot>("SOT", Sot::kDoc, Sot::paramSchema());
}
