#pragma once

#include <sot/entity.hpp>

#include "feature_support.hpp"
#include "lie.hpp"

namespace sot::features {

/// sot-core's FeaturePoint6d: the pose of an op-point against a desired pose. The error is
/// e = (R^T (p - p*), theta-u of R*^T R), in the op-point's frame, then selected by `selec`
/// (x y z rx ry rz). Its Jacobian is the exact derivative of e along the op-point's body twist
/// (the log map's Jacobian included), times Jq. errordot is e's derivative from the reference
/// moving at its body twist `referenceVelocity`.
class FeaturePoint6d : public Entity {
 public:
  static constexpr const char* kDoc =
      "Pose error of an op-point against a reference (translation and theta-u, op-point frame)";

  explicit FeaturePoint6d(const std::string& name);

  void validate(ValidationContext& ctx) const override;

 private:
  void computeError(Vector& e, Time t);
  void computeJacobian(Matrix& j, Time t);
  void computeErrordot(Vector& d, Time t);

  /// The pose error and its derivatives, computed with `error` and read by the other outputs,
  /// which depend on `error` for that.
  PoseError pe_;
  Input<Homogeneous> position_{this, "position"};
  Input<Matrix> jq_{this, "Jq", Shape{6, -1}};
  Input<Homogeneous> reference_{this, "reference"};
  Input<Vector> referenceVelocity_{this, "referenceVelocity", Vector(Vector::Zero(6)), Shape{6}};
  SelectionInput selec_{this, "selec", 6, "x y z rx ry rz"};
  Output<Vector> error_{this,
                        "error",
                        [this](Vector& e, Time t) { computeError(e, t); },
                        {&position_, &reference_, &selec_}};
  Output<Matrix> jacobian_{this,
                           "jacobian",
                           [this](Matrix& j, Time t) { computeJacobian(j, t); },
                           {&error_, &jq_, &selec_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { computeErrordot(d, t); },
                           {&error_, &referenceVelocity_, &selec_}};
};

}  // namespace sot::features
