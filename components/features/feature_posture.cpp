#include "feature_posture.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <sot/error.hpp>

#include "feature_support.hpp"
#include "lie.hpp"

namespace sot::features {

FeaturePosture::FeaturePosture(const std::string& name) : Entity(name) {}

ParamSchema FeaturePosture::paramSchema() {
  ParamSchema s;
  s.add("dofs", ParamType::String,
        "Selected coordinates of q: one character 0 or 1 per coordinate (default: all, or all "
        "but the free flyer with floating_base)")
      .matching("^[01]+$");
  s.add("floating_base", ParamType::Bool,
        "q starts with a free flyer (x, y, z, roll, pitch, yaw): left out by default, and mapped "
        "exactly onto the base twist when dofs selects it")
      .byDefault(false);
  return s;
}

void FeaturePosture::configure(const Params& params) {
  floatingBase_ = params.has("floating_base") && params.getBool("floating_base");
  dofs_ = params.has("dofs") ? params.getString("dofs") : std::string();
  if (params.has("dofs") && (dofs_.empty() || dofs_.find_first_not_of("01") != std::string::npos)) {
    throw Error(ErrorCode::InvalidArgument, "FeaturePosture " + this->name() +
                                                ": param dofs: expected characters 0 or 1, got \"" +
                                                dofs_ + "\"");
  }
}

bool FeaturePosture::selected(Eigen::Index i) const {
  if (!dofs_.empty()) return dofs_[static_cast<std::size_t>(i)] == '1';
  return !floatingBase_ || i >= 6;
}

std::pair<Eigen::Index, Eigen::Index> FeaturePosture::dimensions(Time t) {
  const Eigen::Index nv = state_(t).size();
  if (!checkSize(posture_, posture_(t), nv)) return {-1, 0};
  if (!dofs_.empty() && static_cast<Eigen::Index>(dofs_.size()) != nv) {
    reportFault(&state_, ErrorCode::InvalidArgument, "size %lld, but param dofs has %zu characters",
                static_cast<long long>(nv), dofs_.size());
    return {-1, 0};
  }
  if (floatingBase_ && nv < 6) {
    reportFault(&state_, ErrorCode::InvalidArgument,
                "size %lld, but floating_base needs a state of size >= 6",
                static_cast<long long>(nv));
    return {-1, 0};
  }
  Eigen::Index m = 0;
  for (Eigen::Index i = 0; i < nv; ++i) m += selected(i) ? 1 : 0;
  return {nv, m};
}

void FeaturePosture::computeError(Vector& e, Time t) {
  const auto [nv, m] = dimensions(t);
  if (nv < 0) return;
  const Vector& q = state_(t);
  const Vector& q0 = posture_(t);
  e.resize(m);
  for (Eigen::Index i = 0, r = 0; i < nv; ++i) {
    if (selected(i)) e(r++) = q(i) - q0(i);
  }
}

void FeaturePosture::computeJacobian(Matrix& j, Time t) {
  const auto [nv, m] = dimensions(t);
  if (nv < 0) return;
  const Vector& q = state_(t);
  j.setZero(m, nv);
  Matrix3 rot = Matrix3::Identity();
  Matrix3 rates = Matrix3::Identity();
  if (floatingBase_) {
    const double cr = std::cos(q(3)), sr = std::sin(q(3));
    const double cp = std::cos(q(4)), tp = std::tan(q(4));
    rot = (Eigen::AngleAxisd(q(5), Vector3::UnitZ()) * Eigen::AngleAxisd(q(4), Vector3::UnitY()) *
           Eigen::AngleAxisd(q(3), Vector3::UnitX()))
              .toRotationMatrix();
    // Body angular velocity w = E(roll, pitch) (roll, pitch, yaw)'; this is E^-1, singular at
    // pitch = +-pi/2 where roll and yaw align.
    rates << 1.0, sr * tp, cr * tp, 0.0, cr, -sr, 0.0, sr / cp, cr / cp;
  }
  for (Eigen::Index i = 0, r = 0; i < nv; ++i) {
    if (!selected(i)) continue;
    if (floatingBase_ && i < 3) {
      j.block<1, 3>(r, 0) = rot.row(i);  // (x, y, z)' = R v_linear
    } else if (floatingBase_ && i < 6) {
      j.block<1, 3>(r, 3) = rates.row(i - 3);
    } else {
      j(r, i) = 1.0;
    }
    ++r;
  }
}

void FeaturePosture::computeErrordot(Vector& d, Time t) {
  const auto [nv, m] = dimensions(t);
  if (nv < 0) return;
  const Vector& dq0 = postureDot_(t);
  d.setZero(m);
  if (dq0.size() == 0 || !checkSize(postureDot_, dq0, nv)) return;
  for (Eigen::Index i = 0, r = 0; i < nv; ++i) {
    if (selected(i)) d(r++) = -dq0(i);
  }
}

void FeaturePosture::validate(ValidationContext& ctx) const {
  const Vector* q = ValidationContext::known(state_);
  if (q == nullptr) return;
  validateSize(ctx, posture_, q->size());
  if (!dofs_.empty() && static_cast<Eigen::Index>(dofs_.size()) != q->size()) {
    ctx.fail(state_, "has size " + std::to_string(q->size()) + ", but param dofs has " +
                         std::to_string(dofs_.size()) + " characters");
  }
}

}  // namespace sot::features
