#include "feature_joint_limits.hpp"

#include <cmath>
#include <sot/error.hpp>

#include "feature_support.hpp"

namespace sot::features {

FeatureJointLimits::FeatureJointLimits(const std::string& name) : Entity(name) {}

ParamSchema FeatureJointLimits::paramSchema() {
  ParamSchema s;
  s.add("threshold", ParamType::Double,
        "Width of the band inside each limit, as a fraction of the joint's range")
      .byDefault(0.1)
      .above(0.0)
      .atMost(0.5);
  return s;
}

void FeatureJointLimits::configure(const Params& params) {
  if (params.has("threshold")) threshold_ = params.getDouble("threshold");
  if (!(threshold_ > 0.0 && threshold_ <= 0.5)) {
    throw Error(ErrorCode::InvalidArgument, "FeatureJointLimits " + name() +
                                                ": param threshold must be in (0, 0.5], got " +
                                                number(threshold_));
  }
}

Eigen::Index FeatureJointLimits::dimension(Time t) {
  const Eigen::Index nv = joint_(t).size();
  if (!checkSize(upperJl_, upperJl_(t), nv) || !checkSize(lowerJl_, lowerJl_(t), nv)) return -1;
  const Vector& lower = lowerJl_.value();
  const Vector& upper = upperJl_.value();
  for (Eigen::Index i = 0; i < nv; ++i) {
    if (lower(i) > upper(i)) {
      reportFault(&lowerJl_, ErrorCode::InvalidArgument,
                  "coordinate %lld has lowerJl %g above upperJl %g", static_cast<long long>(i),
                  lower(i), upper(i));
      return -1;
    }
  }
  return nv;
}

double FeatureJointLimits::errorOf(double q, double lower, double upper) const {
  const double range = upper - lower;
  if (!std::isfinite(range)) return 0.0;
  const double band = threshold_ * range;
  if (q > upper - band) return q - (upper - band);
  if (q < lower + band) return q - (lower + band);
  return 0.0;
}

void FeatureJointLimits::computeError(Vector& e, Time t) {
  const Eigen::Index nv = dimension(t);
  if (nv < 0) return;
  const Vector& q = joint_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& upper = upperJl_(t);
  e.resize(nv);
  for (Eigen::Index i = 0; i < nv; ++i) e(i) = errorOf(q(i), lower(i), upper(i));
}

void FeatureJointLimits::computeJacobian(Matrix& j, Time t) {
  const Eigen::Index nv = dimension(t);
  if (nv < 0) return;
  const Vector& q = joint_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& upper = upperJl_(t);
  j.setZero(nv, nv);
  for (Eigen::Index i = 0; i < nv; ++i) {
    if (errorOf(q(i), lower(i), upper(i)) != 0.0) j(i, i) = 1.0;
  }
}

void FeatureJointLimits::validate(ValidationContext& ctx) const {
  const Vector* q = ValidationContext::known(joint_);
  if (q == nullptr) return;
  validateSize(ctx, upperJl_, q->size());
  validateSize(ctx, lowerJl_, q->size());
}

}  // namespace sot::features
