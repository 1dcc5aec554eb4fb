// The SOT's tick: read the tasks and the limits, solve, publish. Nothing here allocates once
// the stack and the sizes are known (sizes checked first; what does not fit is reported as a
// fault, which the scheduler latches).
#include <cmath>
#include <sot/error.hpp>
#include <string>

#include "sot_entity.hpp"
#include "sot_slot.hpp"

namespace sot::solver {

namespace {

/// Limits beyond this are none: Dynamic writes the largest double for unbounded joints.
constexpr double kUnbounded = 1e30;

bool bounded(double v) { return std::isfinite(v) && std::abs(v) < kUnbounded; }

/// x * 0 is 0 for a finite x and NaN otherwise: a sum that vectorises, about 4x faster than
/// Eigen's allFinite() on a stack's Jacobians.
bool finite(const Matrix& m) { return (m.array() * 0.0).sum() == 0.0; }

long long size(Eigen::Index n) { return static_cast<long long>(n); }

}  // namespace

bool Sot::optionalFits(const Input<Vector>& in) {
  const Vector& v = in.value();
  if (v.size() != 0 && v.size() != nv_) {
    reportFault(&in, ErrorCode::InvalidArgument, "size %lld, expected %lld (or empty: unused)",
                size(v.size()), size(nv_));
    return false;
  }
  if (v.size() != 0 && v.hasNaN()) {
    reportFault(&in, ErrorCode::InvalidArgument, "is not a number");
    return false;
  }
  return true;
}

bool Sot::checkTask(const Slot& slot, const Matrix& J, const Vector& lower, const Vector& upper) {
  const char* name = slot.name.c_str();
  if (slot.jacobian.source() == nullptr) {
    reportFault(&control_, ErrorCode::NotPlugged,
                "task %s: jacobian:%s is not plugged (was the task deleted?)", name, name);
    return false;
  }
  if (J.cols() != nv_) {
    reportFault(&control_, ErrorCode::InvalidArgument,
                "task %s: jacobian has %lld columns, expected %lld (the SOT's dimension)", name,
                size(J.cols()), size(nv_));
    return false;
  }
  if (lower.size() != J.rows() || upper.size() != J.rows()) {
    const bool low = lower.size() != J.rows();
    reportFault(&control_, ErrorCode::InvalidArgument,
                "task %s: jacobian has %lld rows but %s has size %lld", name, size(J.rows()),
                low ? (slot.upper ? "taskMin" : "task") : "taskMax",
                size(low ? lower.size() : upper.size()));
    return false;
  }
  if (!finite(J)) {
    reportFault(&control_, ErrorCode::InvalidArgument, "task %s: jacobian is not finite", name);
    return false;
  }
  // An equality must be finite; a bound may be infinite (no bound on that side), never NaN.
  if (slot.upper ? (lower.hasNaN() || upper.hasNaN()) : !lower.allFinite()) {
    reportFault(&control_, ErrorCode::InvalidArgument, "task %s: %s", name,
                slot.upper ? "taskMin or taskMax is NaN" : "task is not finite");
    return false;
  }
  return true;
}

bool Sot::buildLimits(Time t, bool& limited) {
  const Vector& q = state_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& upper = upperJl_(t);
  const Vector& velocity = upperVl_(t);
  // Every size is checked, used or not.
  if (!optionalFits(state_) || !optionalFits(lowerJl_) || !optionalFits(upperJl_) ||
      !optionalFits(upperVl_)) {
    return false;
  }
  const bool position = q.size() != 0 && (lower.size() != 0 || upper.size() != 0);
  const bool speed = velocity.size() != 0;
  limited = position || speed;
  if (!limited) return true;
  for (Eigen::Index j = 0; j < nv_; ++j) {
    double lo = -kInfinity;
    double hi = kInfinity;
    const bool selected = selection_.empty() || selection_[static_cast<std::size_t>(j)];
    if (selected && position) {
      // Where the joint may go within one period: (limit - q) / period.
      if (lower.size() != 0 && bounded(lower(j))) lo = (lower(j) - q(j)) / period_;
      if (upper.size() != 0 && bounded(upper(j))) hi = (upper(j) - q(j)) / period_;
    }
    if (selected && speed && bounded(velocity(j))) {
      const double v = std::abs(velocity(j));
      lo = std::max(lo, -v);
      hi = std::min(hi, v);
      // Out of its range by more than a period's travel: back at full speed, the speed wins.
      if (lo > hi) lo = hi = lo > v ? v : -v;
    }
    limitLower_(j) = lo;
    limitUpper_(j) = hi;
  }
  return true;
}

void Sot::computeControl(Vector& u, Time t) {
  if (nv_ == 0) {
    reportFault(&control_, ErrorCode::InvalidArgument, "param dimension is not set");
    return;
  }
  const double mu = damping_(t);
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    reportFault(&damping_, ErrorCode::InvalidArgument, "damping must be finite and >= 0, got %g",
                mu);
    return;
  }
  levels_.clear();
  if (!buildLimits(t, limited_)) return;
  if (limited_) levels_.push_back(Level::bounds(limitRows_, limitLower_, limitUpper_));
  for (const auto& slot : stack_) {
    const Matrix& J = slot->jacobian(t);
    const Vector& lower = slot->lower(t);
    const Vector& upper = slot->upper ? (*slot->upper)(t) : lower;
    if (!checkTask(*slot, J, lower, upper)) return;
    levels_.push_back(Level::bounds(J, lower, upper));
  }
  const Vector& q0 = q0_(t);
  if (!optionalFits(q0_)) return;
  const bool follow = q0.size() != 0;
  if (follow && !q0.allFinite()) {
    reportFault(&q0_, ErrorCode::InvalidArgument, "is not finite");
    return;
  }
  solver_.options().damping = mu;
  // Every level was checked above: the solver's own checks (it throws on misuse) pass.
  u = solver_.solve(levels_, follow ? &q0 : nullptr);
  publishReports(t);
}

void Sot::validate(ValidationContext& ctx) const {
  for (const Input<Vector>* in : {&q0_, &state_, &lowerJl_, &upperJl_, &upperVl_}) {
    const Vector* v = ValidationContext::known(*in);
    if (v != nullptr && v->size() != 0 && v->size() != nv_) {
      ctx.fail(*in, "has size " + std::to_string(v->size()) + ", expected " + std::to_string(nv_) +
                        " (the SOT's dimension) or 0 (unused)");
    }
  }
}

void Sot::reset() { solver_.resetWarmStart(); }

}  // namespace sot::solver
