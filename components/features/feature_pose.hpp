#pragma once

#include <sot/entity.hpp>

#include "feature_support.hpp"
#include "lie.hpp"

namespace sot::features {

/// The relative pose of two op-points: frame B seen from frame A (aMb = oMa^-1 oMb) against
/// the desired aMb* (`reference`). The error is FeaturePoint6d's with aMb as the current pose:
/// (Rab^T (pab - pab*), theta-u of Rab*^T Rab), in frame B, then selected. Its Jacobian is the
/// exact derivative along the relative body twist JqB v - Ad(bMa) JqA v. errordot comes from the
/// reference moving at its body twist `referenceVelocity` (in B*, relative to A).
class FeaturePose : public Entity {
 public:
  static constexpr const char* kDoc =
      "Error of the pose of frame B in frame A against a reference (translation and theta-u)";

  explicit FeaturePose(const std::string& name);

  void validate(ValidationContext& ctx) const override;

 private:
  Homogeneous relative(Time t);
  void computeError(Vector& e, Time t);
  void computeJacobian(Matrix& j, Time t);
  void computeErrordot(Vector& d, Time t);

  /// aMb and its pose error with derivatives, computed with `error` and read by the other
  /// outputs, which depend on `error` for that.
  Homogeneous ab_ = Homogeneous::Identity();
  PoseError pe_;
  Input<Homogeneous> positionA_{this, "positionA"};
  Input<Matrix> jqA_{this, "JqA", Shape{6, -1}};
  Input<Homogeneous> positionB_{this, "positionB"};
  Input<Matrix> jqB_{this, "JqB", Shape{6, -1}};
  Input<Homogeneous> reference_{this, "reference"};
  Input<Vector> referenceVelocity_{this, "referenceVelocity", Vector(Vector::Zero(6)), Shape{6}};
  SelectionInput selec_{this, "selec", 6, "x y z rx ry rz"};
  Output<Vector> error_{this,
                        "error",
                        [this](Vector& e, Time t) { computeError(e, t); },
                        {&positionA_, &positionB_, &reference_, &selec_}};
  Output<Matrix> jacobian_{this,
                           "jacobian",
                           [this](Matrix& j, Time t) { computeJacobian(j, t); },
                           {&error_, &jqA_, &jqB_, &selec_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { computeErrordot(d, t); },
                           {&error_, &referenceVelocity_, &selec_}};
};

}  // namespace sot::features
