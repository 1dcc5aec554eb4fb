#pragma once

#include <sot/entity.hpp>
#include <string>

namespace sot::features {

/// sot-core's FeaturePosture: error = state - posture on the selected coordinates of q, in
/// increasing index order. Param `dofs` selects them (a 0/1 string of length nv); without it,
/// every coordinate, or every one but the free flyer's six when `floating_base` is true. The
/// Jacobian rows are the derivatives of the selected coordinates with respect to v: unit rows
/// for joints, and for a selected free-flyer coordinate the map from the base's body twist to
/// the rates of (x, y, z) and of (roll, pitch, yaw). errordot = -postureDot, selected.
class FeaturePosture : public Entity {
 public:
  static constexpr const char* kDoc = "Error of the configuration against a reference posture";

  explicit FeaturePosture(const std::string& name);
  static ParamSchema paramSchema();

 protected:
  void configure(const Params& params) override;

  void validate(ValidationContext& ctx) const override;

 private:
  /// Checks the sizes at t and returns nv and the number of selected coordinates.
  /// (nv, selected rows); nv = -1 after reporting a fault.
  std::pair<Eigen::Index, Eigen::Index> dimensions(Time t);
  bool selected(Eigen::Index i) const;
  void computeError(Vector& e, Time t);
  void computeJacobian(Matrix& j, Time t);
  void computeErrordot(Vector& d, Time t);

  std::string dofs_;
  bool floatingBase_ = false;
  Input<Vector> state_{this, "state"};
  Input<Vector> posture_{this, "posture"};
  Input<Vector> postureDot_{this, "postureDot", Vector()};
  Output<Vector> error_{
      this, "error", [this](Vector& e, Time t) { computeError(e, t); }, {&state_, &posture_}};
  Output<Matrix> jacobian_{
      this, "jacobian", [this](Matrix& j, Time t) { computeJacobian(j, t); }, {&state_, &posture_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { computeErrordot(d, t); },
                           {&state_, &posture_, &postureDot_}};
};

}  // namespace sot::features
