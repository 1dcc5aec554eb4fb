#pragma once

#include <sot/entity.hpp>

namespace sot::features {

/// sot-core's FeatureJointLimits. For each coordinate i with finite limits, the band of width
/// threshold * (upperJl_i - lowerJl_i) inside each limit is the danger zone: in it, error_i is
/// the distance past the band's inner edge (positive near the upper limit, negative near the
/// lower one), so that a task driving the error to zero pushes the joint back out of the zone;
/// elsewhere error_i = 0. m = nv always: the Jacobian has a unit row for each coordinate in a
/// zone and a zero row for the others, so that sizes never change from tick to tick. Unbounded
/// coordinates (a non-finite range: the free flyer, continuous joints) are never in a zone.
class FeatureJointLimits : public Entity {
 public:
  static constexpr const char* kDoc =
      "Pushes joints that come within a band near their position limits back out of it";

  explicit FeatureJointLimits(const std::string& name);
  static ParamSchema paramSchema();

 protected:
  void configure(const Params& params) override;

  void validate(ValidationContext& ctx) const override;

 private:
  /// The error of a coordinate at q between its limits (0 outside the zones).
  double errorOf(double q, double lower, double upper) const;
  /// Checks the three sizes and the limits' order at t and returns nv; -1 after reporting a
  /// fault.
  Eigen::Index dimension(Time t);
  void computeError(Vector& e, Time t);
  void computeJacobian(Matrix& j, Time t);

  double threshold_ = 0.1;
  Input<Vector> joint_{this, "joint"};
  Input<Vector> upperJl_{this, "upperJl"};
  Input<Vector> lowerJl_{this, "lowerJl"};
  Output<Vector> error_{this,
                        "error",
                        [this](Vector& e, Time t) { computeError(e, t); },
                        {&joint_, &upperJl_, &lowerJl_}};
  Output<Matrix> jacobian_{this,
                           "jacobian",
                           [this](Matrix& j, Time t) { computeJacobian(j, t); },
                           {&joint_, &upperJl_, &lowerJl_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { d.setZero(dimension(t)); },
                           {&joint_, &upperJl_, &lowerJl_}};
};

}  // namespace sot::features
