#include "joint_limitator.hpp"

#include <sot/error.hpp>
#include <string>

#include "checks.hpp"

namespace sot::operators {

JointLimitator::JointLimitator(const std::string& name) : Entity(name) {}

ParamSchema JointLimitator::paramSchema() {
  ParamSchema s;
  s.add("dt", ParamType::Double,
        "Time step over which a velocity is applied, s (upstream: 0.005, fixed); the loop "
        "period gives the tightest limits")
      .byDefault(0.005)
      .above(0);
  return s;
}

void JointLimitator::configure(const Params& params) {
  if (params.has("dt")) dt_ = params.getDouble("dt");
}

void JointLimitator::computeControl(Vector& u, Time t) {
  const Vector& q = joint_(t);
  const Vector& upper = upperJl_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& in = controlIN_(t);
  const Eigen::Index n = q.size();
  for (const Input<Vector>* limit : {&upperJl_, &lowerJl_}) {
    if (limit->value().size() != n) {
      reportFault(limit, ErrorCode::InvalidArgument, "size %lld, expected %lld (the size of joint)",
                  static_cast<long long>(limit->value().size()), static_cast<long long>(n));
      return;
    }
  }
  if (in.size() > n) {
    reportFault(&controlIN_, ErrorCode::InvalidArgument,
                "size %lld, expected at most %lld (the size of joint)",
                static_cast<long long>(in.size()), static_cast<long long>(n));
    return;
  }
  const Eigen::Index offset = n - in.size();
  u.resize(in.size());
  for (Eigen::Index i = 0; i < in.size(); ++i) {
    const Eigen::Index j = i + offset;
    const double next = q(j) + dt_ * in(i);
    const bool leaves = (in(i) > 0 && next > upper(j)) || (in(i) < 0 && next < lower(j));
    u(i) = leaves ? 0.0 : in(i);
  }
}

void JointLimitator::validate(ValidationContext& ctx) const {
  const Vector* q = ValidationContext::known(joint_);
  if (q == nullptr) return;
  for (const Input<Vector>* limit : {&upperJl_, &lowerJl_}) {
    const Vector* v = ValidationContext::known(*limit);
    if (v != nullptr && v->size() != q->size()) {
      ctx.fail(*limit, "has size " + std::to_string(v->size()) + ", expected " +
                           std::to_string(q->size()) + " (the size of joint)");
    }
  }
}

}  // namespace sot::operators
