#pragma once

#include <map>
#include <memory>
#include <sot/entity.hpp>
#include <string>

#include "engine.hpp"

namespace sot::dynamics {

/// The seed's sot-dynamic (docs/components/dynamics.md): a robot model from URDF. Inputs position,
/// velocity and acceleration (size nv); outputs, per op-point NAME, its pose NAME and Jacobian
/// JNAME (local frame, rows [linear; angular]) and JNAME_world (world axes); com, Jcom, inertia,
/// dynamicDrift, gravityTorque, the centroidal momentum (momenta, Jmomenta), zmp (floating
/// base) and the limits. Every output is computed only when read: reading com alone runs
/// forward kinematics, not the mass matrix. The native engine computes them; DynamicSimbody
/// swaps in the Simbody twin.
class Dynamic : public Entity {
 public:
  static constexpr const char* kDoc =
      "Kinematics and dynamics of a robot from URDF: op-point poses and Jacobians, centre of "
      "mass, inertia matrix, drift and gravity torques";

  explicit Dynamic(const std::string& name);
  ~Dynamic() override;
  static ParamSchema paramSchema();

  /// Adds op-point NAME on URDF link or joint FRAME (outputs NAME and JNAME).
  void createOpPoint(const std::string& name, const std::string& frame);
  const RobotModel& model() const { return *model_; }
  void validate(ValidationContext& ctx) const override;

 protected:
  void configure(const Params& params) override;
  /// The engine behind the outputs, built once the model is loaded from `urdf`.
  virtual std::unique_ptr<Engine> makeEngine(std::shared_ptr<const RobotModel> model,
                                             const std::string& urdf);

 private:
  struct OpPoint;
  void kinematics(std::int64_t& stamp, Time t);
  /// Whether `v`, read from `in`, has size nv; false after reporting a fault.
  bool sizeFits(const Input<Vector>& in, const Vector& v);
  void zmp(Vector& p, Time t);
  std::string displayModel() const;

  std::shared_ptr<const RobotModel> model_;
  std::string urdfText_;
  std::unique_ptr<Engine> engine_;
  Vector zero_;
  Vector tau_;
  std::map<std::string, std::unique_ptr<OpPoint>> opPoints_;

  Input<Vector> position_{this, "position"};
  Input<Vector> velocity_{this, "velocity"};
  Input<Vector> acceleration_{this, "acceleration"};
  /// Forward kinematics of `position`, shared by every output (its value counts the updates).
  Output<std::int64_t> kinematics_{
      this, "kinematics", [this](std::int64_t& n, Time t) { kinematics(n, t); }, {&position_}};
  Output<Vector> com_;
  Output<Matrix> jcom_;
  Output<Matrix> inertia_;
  Output<Vector> dynamicDrift_;
  Output<Vector> gravityTorque_;
  Output<Vector> momenta_;
  Output<Matrix> jmomenta_;
  Output<Vector> zmp_;
  Output<Vector> lowerJl_{this, "lowerJl"};
  Output<Vector> upperJl_{this, "upperJl"};
  Output<Vector> upperVl_{this, "upperVl"};
  Output<Vector> upperTl_{this, "upperTl"};
};

}  // namespace sot::dynamics
