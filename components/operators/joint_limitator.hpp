#pragma once

#include <sot/entity.hpp>

namespace sot::operators {

/// sot-core's JointLimitator: passes the velocities of `controlIN` through, except those that
/// would carry a joint of `joint` beyond `upperJl` or below `lowerJl` within the time step
/// `dt`, which it sets to zero. A velocity that brings a joint back inside passes. With a
/// floating base the limits of the first 6 coordinates are -+ the largest double (as Dynamic
/// gives them), so those velocities always pass. `controlIN` may be shorter than `joint`: it
/// then drives its last coordinates (upstream's offset).
class JointLimitator : public Entity {
 public:
  static constexpr const char* kDoc =
      "Zeroes the velocities of controlIN that would carry joint out of [lowerJl, upperJl] "
      "within dt: control";

  explicit JointLimitator(const std::string& name);
  static ParamSchema paramSchema();

 protected:
  void configure(const Params& params) override;
  void validate(ValidationContext& ctx) const override;

 private:
  void computeControl(Vector& u, Time t);

  double dt_ = 0.005;  ///< set once by configure, before any evaluation
  Input<Vector> joint_{this, "joint"};
  Input<Vector> upperJl_{this, "upperJl"};
  Input<Vector> lowerJl_{this, "lowerJl"};
  Input<Vector> controlIN_{this, "controlIN"};
  Output<Vector> control_{this,
                          "control",
                          [this](Vector& u, Time t) { computeControl(u, t); },
                          {&joint_, &upperJl_, &lowerJl_, &controlIN_}};
};

}  // namespace sot::operators
