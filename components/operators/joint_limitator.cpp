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
  if (upper.size() != n) throwSizeOf(upperJl_, upper.size(), n, "the size of " + joint_.fullName());
  if (lower.size() != n) throwSizeOf(lowerJl_, lower.size(), n, "the size of " + joint_.fullName());
  if (in.size() > n) {
    throw Error(ErrorCode::InvalidArgument, controlIN_.fullName() + " has size " +
                                                std::to_string(in.size()) + ", expected at most " +
                                                std::to_string(n) + " (the size of " +
                                                joint_.fullName() + ")");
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

}  // namespace sot::operators
