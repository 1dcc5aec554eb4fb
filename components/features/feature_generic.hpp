#pragma once

#include <sot/entity.hpp>

namespace sot::features {

/// sot-core's FeatureGeneric: any error and Jacobian computed elsewhere, passed through
/// unchanged (errorIN -> error, jacobianIN -> jacobian). errordotIN is optional: left empty
/// (its default), errordot is zeros of the error's size.
class FeatureGeneric : public Entity {
 public:
  static constexpr const char* kDoc =
      "Passes an error and its Jacobian computed elsewhere through as a feature";

  explicit FeatureGeneric(const std::string& name);

  void validate(ValidationContext& ctx) const override;

 private:
  void computeJacobian(Matrix& j, Time t);
  void computeErrordot(Vector& d, Time t);

  Input<Vector> errorIN_{this, "errorIN"};
  Input<Matrix> jacobianIN_{this, "jacobianIN"};
  Input<Vector> errordotIN_{this, "errordotIN", Vector()};
  Output<Vector> error_{this, "error", [this](Vector& e, Time t) { e = errorIN_(t); }, {&errorIN_}};
  Output<Matrix> jacobian_{this,
                           "jacobian",
                           [this](Matrix& j, Time t) { computeJacobian(j, t); },
                           {&errorIN_, &jacobianIN_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { computeErrordot(d, t); },
                           {&errorIN_, &errordotIN_}};
};

}  // namespace sot::features
