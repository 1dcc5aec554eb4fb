#pragma once

#include <sot/entity.hpp>

#include "feature_support.hpp"

namespace sot::features {

/// sot-core's FeatureCom: error = com - reference, selected by `selec` (x y z); the Jacobian is
/// the selected rows of Jcom; errordot = -referenceVelocity, selected.
class FeatureCom : public Entity {
 public:
  static constexpr const char* kDoc = "Error of the centre of mass against a reference position";

  explicit FeatureCom(const std::string& name);

  void validate(ValidationContext& ctx) const override;

 private:
  void computeError(Vector& e, Time t);
  void computeJacobian(Matrix& j, Time t);
  void computeErrordot(Vector& d, Time t);

  Input<Vector> com_{this, "com", Shape{3}};
  Input<Matrix> jcom_{this, "Jcom", Shape{3, -1}};
  Input<Vector> reference_{this, "reference", Shape{3}};
  Input<Vector> referenceVelocity_{this, "referenceVelocity", Vector(Vector::Zero(3)), Shape{3}};
  SelectionInput selec_{this, "selec", 3, "x y z"};
  Output<Vector> error_{this,
                        "error",
                        [this](Vector& e, Time t) { computeError(e, t); },
                        {&com_, &reference_, &selec_}};
  Output<Matrix> jacobian_{
      this, "jacobian", [this](Matrix& j, Time t) { computeJacobian(j, t); }, {&jcom_, &selec_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { computeErrordot(d, t); },
                           {&referenceVelocity_, &selec_}};
};

}  // namespace sot::features
