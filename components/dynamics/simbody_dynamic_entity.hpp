#pragma once

#include "dynamic_entity.hpp"

namespace sot::dynamics {

/// `Dynamic` with the Simbody twin behind its outputs: the same params, signals and commands,
/// computed by Simbody from the URDF (fixed joints kept as welds). For cross-checks and
/// simulation; it allocates on every computation, so it is not for the real-time path.
class DynamicSimbody : public Dynamic {
 public:
  static constexpr const char* kDoc =
      "Dynamic computed by Simbody instead of the native engine (same params, signals and "
      "commands); allocates, not for the real-time path";

  explicit DynamicSimbody(const std::string& name) : Dynamic(name) {}

 protected:
  std::unique_ptr<Engine> makeEngine(std::shared_ptr<const RobotModel> model,
                                     const std::string& urdf) override;
};

}  // namespace sot::dynamics
