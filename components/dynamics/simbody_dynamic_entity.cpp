#include "simbody_dynamic_entity.hpp"

#include "simbody_engine.hpp"

namespace sot::dynamics {

std::unique_ptr<Engine> DynamicSimbody::makeEngine(std::shared_ptr<const RobotModel> model,
                                                   const std::string& urdf) {
  return makeSimbodyEngine(std::move(model), urdf);
}

}  // namespace sot::dynamics
