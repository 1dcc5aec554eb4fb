#pragma once

#include <sot/entity.hpp>

#include "lie.hpp"

namespace sot::features {

/// An image point: the world point `target` seen by a pinhole camera at `position`, in
/// normalised coordinates s = (X/Z, Y/Z) of the target in the camera's optical frame (x right,
/// y down, z forward). error = s - reference; the Jacobian is the interaction matrix L of a
/// point at depth Z times the optical frame's body twist (Jq mapped onto its axes). Param
/// `camera_axes` says how `position` is oriented: "z_forward" (it is the optical frame) or
/// "x_forward" (x forward, y left, z up, like the shipped robots' `gaze` links). A target with
/// Z <= min_depth is not visible: `visible` is false and error, jacobian and errordot are zero.
class FeatureVisualPoint : public Entity {
 public:
  static constexpr const char* kDoc =
      "Image error of a world point seen by a camera (normalised coordinates, interaction matrix)";

  explicit FeatureVisualPoint(const std::string& name);
  static ParamSchema paramSchema();

 protected:
  void configure(const Params& params) override;

  void validate(ValidationContext& ctx) const override;

 private:
  /// The target in the optical frame at t; false after reporting a fault.
  bool targetInCamera(Time t, Vector3& p);
  bool isVisible(Time t);
  bool visible(const Vector3& p) const { return p.z() > minDepth_; }
  void computeError(Vector& e, Time t);
  void computeJacobian(Matrix& j, Time t);
  void computeErrordot(Vector& d, Time t);

  Matrix3 axes_ = Matrix3::Identity();  ///< the optical frame's axes in `position`'s frame
  double minDepth_ = 0.01;
  Input<Homogeneous> position_{this, "position"};
  Input<Matrix> jq_{this, "Jq", Shape{6, -1}};
  Input<Vector> target_{this, "target", Shape{3}};
  Input<Vector> reference_{this, "reference", Vector(Vector::Zero(2)), Shape{2}};
  Input<Vector> referenceVelocity_{this, "referenceVelocity", Vector(Vector::Zero(2)), Shape{2}};
  Output<Vector> error_{this,
                        "error",
                        [this](Vector& e, Time t) { computeError(e, t); },
                        {&position_, &target_, &reference_}};
  Output<Matrix> jacobian_{this,
                           "jacobian",
                           [this](Matrix& j, Time t) { computeJacobian(j, t); },
                           {&position_, &jq_, &target_}};
  Output<Vector> errordot_{this,
                           "errordot",
                           [this](Vector& d, Time t) { computeErrordot(d, t); },
                           {&position_, &target_, &referenceVelocity_}};
  Output<bool> visible_{
      this, "visible", [this](bool& v, Time t) { v = isVisible(t); }, {&position_, &target_}};
};

}  // namespace sot::features
