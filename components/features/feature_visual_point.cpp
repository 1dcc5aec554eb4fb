#include "feature_visual_point.hpp"

#include <sot/error.hpp>

#include "feature_support.hpp"

namespace sot::features {

FeatureVisualPoint::FeatureVisualPoint(const std::string& name) : Entity(name) {
  target_.addRole("target");
}

ParamSchema FeatureVisualPoint::paramSchema() {
  ParamSchema s;
  s.add("camera_axes", ParamType::String,
        "Axes of `position`: z_forward (optical frame: x right, y down, z forward) or x_forward "
        "(x forward, y left, z up, as the robots' gaze links)")
      .byDefault("z_forward")
      .oneOf({"z_forward", "x_forward"});
  s.add("min_depth", ParamType::Double, "Depth in m below which the target is not visible")
      .byDefault(0.01)
      .above(0.0);
  return s;
}

void FeatureVisualPoint::configure(const Params& params) {
  const std::string axes =
      params.has("camera_axes") ? params.getString("camera_axes") : "z_forward";
  if (axes != "z_forward" && axes != "x_forward") {
    throw Error(ErrorCode::InvalidArgument,
                "FeatureVisualPoint " + name() +
                    ": param camera_axes: expected z_forward or x_forward, got \"" + axes + "\"");
  }
  // Columns: the optical x (right), y (down) and z (forward) axes in an x-forward, z-up frame.
  axes_.setIdentity();
  if (axes == "x_forward") axes_ << 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0;
  if (params.has("min_depth")) minDepth_ = params.getDouble("min_depth");
  if (!(minDepth_ > 0.0)) {
    throw Error(ErrorCode::InvalidArgument, "FeatureVisualPoint " + name() +
                                                ": param min_depth must be positive, got " +
                                                number(minDepth_));
  }
}

bool FeatureVisualPoint::targetInCamera(Time t, Vector3& p) {
  const Homogeneous& m = position_(t);
  const Vector& target = target_(t);
  if (!checkSize(target_, target, 3)) return false;
  const Matrix3 r = m.topLeftCorner<3, 3>() * axes_;
  p = r.transpose() * (target.head<3>() - m.topRightCorner<3, 1>());
  return true;
}

void FeatureVisualPoint::computeError(Vector& e, Time t) {
  Vector3 p;
  const Vector& ref = reference_(t);
  if (!targetInCamera(t, p) || !checkSize(reference_, ref, 2)) return;
  e.setZero(2);
  if (visible(p)) e << p.x() / p.z() - ref(0), p.y() / p.z() - ref(1);
}

void FeatureVisualPoint::computeJacobian(Matrix& j, Time t) {
  const Matrix& jq = jq_(t);
  Vector3 p;
  if (!checkShape(jq_, jq, 6, jq.cols()) || !targetInCamera(t, p)) return;
  j.setZero(2, jq.cols());
  if (!visible(p)) return;
  const double z = p.z(), x = p.x() / z, y = p.y() / z;
  // The classic interaction matrix: s' = L (v, w) for the optical frame's body twist.
  Eigen::Matrix<double, 2, 6> l;
  l << -1.0 / z, 0.0, x / z, x * y, -(1.0 + x * x), y,  //
      0.0, -1.0 / z, y / z, 1.0 + y * y, -x * y, -x;
  // The optical frame shares `position`'s origin: its twist is (A^T v, A^T w).
  Eigen::Matrix<double, 2, 6> la;
  la.leftCols<3>() = l.leftCols<3>() * axes_.transpose();
  la.rightCols<3>() = l.rightCols<3>() * axes_.transpose();
  for (Eigen::Index c = 0; c < jq.cols(); ++c) j.col(c) = la * jq.block<6, 1>(0, c);
}

void FeatureVisualPoint::computeErrordot(Vector& d, Time t) {
  const Vector& v = referenceVelocity_(t);
  Vector3 p;
  if (!checkSize(referenceVelocity_, v, 2) || !targetInCamera(t, p)) return;
  d.setZero(2);
  if (visible(p)) d = -v;
}

bool FeatureVisualPoint::isVisible(Time t) {
  Vector3 p;
  return targetInCamera(t, p) && visible(p);
}

void FeatureVisualPoint::validate(ValidationContext& ctx) const { validateRows(ctx, jq_, 6); }

}  // namespace sot::features
