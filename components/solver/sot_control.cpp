// The SOT's tick: read the tasks and the limits, solve, publish. Nothing here allocates once
// the stack and the sizes are known (sizes checked first; errors throw, the scheduler reports
// them and latches the fault).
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

std::string sizes(Eigen::Index n) { return std::to_string(n); }

/// An optional input: unused when empty, else of size nv.
bool used(const Vector& v, Eigen::Index nv, const char* what) {
  if (v.size() != 0 && v.size() != nv) {
    throw Error(ErrorCode::InvalidArgument, std::string(what) + " has size " + sizes(v.size()) +
                                                ", expected " + sizes(nv) + " (or empty: unused)");
  }
  if (v.size() != 0 && v.hasNaN()) {
    throw Error(ErrorCode::InvalidArgument, std::string(what) + " is not a number");
  }
  return v.size() != 0;
}

/// x * 0 is 0 for a finite x and NaN otherwise: a sum that vectorises, about 4x faster than
/// Eigen's allFinite() on a stack's Jacobians.
bool finite(const Matrix& m) { return (m.array() * 0.0).sum() == 0.0; }

}  // namespace

void Sot::checkTask(const Slot& slot, const Matrix& J, const Vector& lower,
                    const Vector& upper) const {
  // Messages are built only on failure: the tick allocates nothing.
  auto fail = [&](ErrorCode code, const std::string& what) {
    throw Error(code, "task " + slot.name + ": " + what);
  };
  if (slot.jacobian.source() == nullptr) {
    fail(ErrorCode::NotPlugged,
         "jacobian:" + slot.name + " is not plugged (was the task deleted?)");
  }
  if (J.cols() != nv_) {
    fail(ErrorCode::InvalidArgument, "jacobian has " + sizes(J.cols()) + " columns, expected " +
                                         sizes(nv_) + " (the SOT's dimension)");
  }
  if (lower.size() != J.rows() || upper.size() != J.rows()) {
    const bool low = lower.size() != J.rows();
    fail(ErrorCode::InvalidArgument, "jacobian has " + sizes(J.rows()) + " rows but " +
                                         (low ? (slot.upper ? "taskMin" : "task") : "taskMax") +
                                         " has size " + sizes(low ? lower.size() : upper.size()));
  }
  if (!finite(J)) fail(ErrorCode::InvalidArgument, "jacobian is not finite");
  // An equality must be finite; a bound may be infinite (no bound on that side), never NaN.
  if (slot.upper ? (lower.hasNaN() || upper.hasNaN()) : !lower.allFinite()) {
    fail(ErrorCode::InvalidArgument,
         slot.upper ? "taskMin or taskMax is NaN" : "task is not finite");
  }
}

bool Sot::buildLimits(Time t) {
  const Vector& q = state_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& upper = upperJl_(t);
  const Vector& velocity = upperVl_(t);
  // Every size is checked, used or not.
  const bool hasState = used(q, nv_, "state");
  const bool hasLower = used(lower, nv_, "lowerJl");
  const bool hasUpper = used(upper, nv_, "upperJl");
  const bool position = hasState && (hasLower || hasUpper);
  const bool speed = used(velocity, nv_, "upperVl");
  if (!position && !speed) return false;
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
  if (nv_ == 0) throw Error(ErrorCode::InvalidArgument, "param dimension is not set");
  const double mu = damping_(t);
  if (!(mu >= 0.0) || !std::isfinite(mu)) {
    throw Error(ErrorCode::InvalidArgument,
                "damping must be finite and >= 0, got " + std::to_string(mu));
  }
  levels_.clear();
  limited_ = buildLimits(t);
  if (limited_) levels_.push_back(Level::bounds(limitRows_, limitLower_, limitUpper_));
  for (const auto& slot : stack_) {
    const Matrix& J = slot->jacobian(t);
    const Vector& lower = slot->lower(t);
    const Vector& upper = slot->upper ? (*slot->upper)(t) : lower;
    checkTask(*slot, J, lower, upper);
    levels_.push_back(Level::bounds(J, lower, upper));
  }
  const Vector& q0 = q0_(t);
  const bool follow = used(q0, nv_, "q0");
  if (follow && !q0.allFinite()) throw Error(ErrorCode::InvalidArgument, "q0 is not finite");
  solver_.options().damping = mu;
  u = solver_.solve(levels_, follow ? &q0 : nullptr);
  publishReports(t);
}

}  // namespace sot::solver
