#pragma once

#include <string>

#include <sot/entity.hpp>

#include "device_config.hpp"

namespace sot::device {

/// sot-core's Device, the kinematic robot (docs/components/*.md; sot-core's names): at every tick
/// its hook integrates `control` (joint velocities, or accelerations in acceleration mode) over one
/// period into the stored outputs `state` (q) and `velocity` (v), the free flyer on SE(3).
/// When plugged (or set), lowerJl/upperJl bound the joint positions and upperVl the joint
/// velocities; the free flyer's entries are never bounded. A control that is not finite, or of
/// the wrong size, is reported as a fault before anything changes: the scheduler latches it,
/// and until it is cleared the device runs its safe action at every tick: q holds, v = 0.
/// reset() goes back to the configured state and velocity.
class Device : public Entity {
 public:
  static constexpr const char* kDoc =
      "Kinematic robot: integrates the control (velocity or acceleration) into state and "
      "velocity at every tick, the free flyer on SE(3), within the joint limits when plugged";

  explicit Device(const std::string& name);
  static ParamSchema paramSchema() { return deviceParamSchema(); }

  /// The configuration with the current state, velocity and control type: reloading an export
  /// resumes where the robot is.
  Params currentParams() const override;

  void tick(const TickContext& ctx) override;
  void safeTick(const TickContext& ctx) noexcept override;
  void reset() override;
  void validate(ValidationContext& ctx) const override;
  /// Upstream's increment: one integration step of dt at the state's next time stamp, for
  /// scripts and tests that run without the loop.
  void increment(double dt);

  void setState(const Vector& q);
  void setVelocity(const Vector& v);
  /// Floating base only: the base pose from a homogeneous matrix.
  void setRoot(const Homogeneous& pose);
  void setControlType(const std::string& type);
  const DeviceConfig& config() const { return config_; }

 protected:
  void configure(const Params& params) override;

 private:
  /// One step; reports a fault (and changes nothing) on inputs that do not fit.
  void integrate(double dt, Time t);
  bool checkInputs(const Vector& u, const Vector& lower, const Vector& upper, const Vector& vmax);
  bool sizeFits(const SignalBase& s, const Vector& v, bool allowEmpty);
  void checkCommandSize(const Vector& v, const char* what) const;
  void saturateVelocity(const Vector& vmax);
  void integrateJoints(double dt, const Vector& lower, const Vector& upper);

  DeviceConfig config_;
  DeviceConfig initial_;  ///< as configured, for reset()
  Vector q_;              ///< work buffers, sized by configure()
  Vector v_;

  Input<Vector> control_{this, "control"};
  Input<Vector> lowerJl_{this, "lowerJl", Vector()};
  Input<Vector> upperJl_{this, "upperJl", Vector()};
  Input<Vector> upperVl_{this, "upperVl", Vector()};
  Output<Vector> state_{this, "state"};
  Output<Vector> velocity_{this, "velocity"};
};

}  // namespace sot::device
