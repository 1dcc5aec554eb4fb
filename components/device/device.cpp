#include "device.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <sot/error.hpp>

#include <robotics/lie.hpp>

namespace sot::device {

namespace {

std::string number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  return toString(Value(x));
}

}  // namespace

Device::Device(const std::string& name) : Entity(name) {
  setPeriodic(true);
  evaluateEachTick(control_);
  evaluateEachTick(lowerJl_);
  evaluateEachTick(upperJl_);
  evaluateEachTick(upperVl_);
  state_.write(Vector(), kNever);
  velocity_.write(Vector(), kNever);
  addCommand("getDimension", "Size of q and v (nv)", [this] {
    return static_cast<std::int64_t>(config_.nv);
  }).setReadOnly();
  addCommand("setState", "Set q (between ticks)", [this](const Vector& q) { setState(q); });
  addCommand("set", "Set q (upstream's name for setState)",
             [this](const Vector& q) { setState(q); });
  addCommand("setVelocity", "Set v (between ticks)", [this](const Vector& v) { setVelocity(v); });
  addCommand("setRoot", "Set the free flyer's pose from a homogeneous matrix",
             [this](const Homogeneous& m) { setRoot(m); });
  addCommand("setControlInputType", "\"velocity\" or \"acceleration\"",
             [this](const std::string& type) { setControlType(type); });
  addCommand("getControlInputType", "\"velocity\" or \"acceleration\"", [this] {
    return std::string(controlTypeName(config_.control));
  }).setReadOnly();
  addCommand("increment", "Integrate once over dt seconds, outside the loop",
             [this](double dt) { increment(dt); });
}

void Device::configure(const Params& params) {
  config_ = deviceConfigFrom(params);
  initial_ = config_;
  reset();
  // Until a controller is plugged, the robot is told to stand still.
  control_.setValue(Value(Vector(Vector::Zero(config_.state.size()))));
}

void Device::reset() {
  // The state and the control type; the inputs are the graph's, not the device's.
  config_ = initial_;
  q_ = config_.state;
  v_ = config_.velocity;
  state_.write(config_.state, kNever);
  velocity_.write(config_.velocity, kNever);
}

Params Device::currentParams() const {
  DeviceConfig now = config_;
  now.state = state_.value();
  now.velocity = velocity_.value();
  return deviceParams(now);
}

void Device::tick(const TickContext& ctx) {
  integrate(config_.period > 0.0 ? config_.period : ctx.period, ctx.time);
}

void Device::safeTick(const TickContext& ctx) noexcept {
  // The safe action of a kinematic robot: it holds where it is, at rest.
  velocity_.mutableValue().setZero();
  velocity_.commit(ctx.time);
  state_.commit(ctx.time);
}

void Device::increment(double dt) {
  if (!(dt > 0.0)) {
    throw Error(ErrorCode::InvalidArgument, "increment: dt must be > 0, got " + number(dt));
  }
  throwingFaults([&] { integrate(dt, state_.time() == kNever ? 0 : state_.time() + 1); });
}

bool Device::sizeFits(const SignalBase& s, const Vector& v, bool allowEmpty) {
  if (v.size() == config_.nv || (allowEmpty && v.size() == 0)) return true;
  reportFault(&s, ErrorCode::InvalidArgument, "size %lld, expected %d (nv)%s",
              static_cast<long long>(v.size()), config_.nv, allowEmpty ? " or 0 (no limit)" : "");
  return false;
}

bool Device::checkInputs(const Vector& u, const Vector& lower, const Vector& upper,
                         const Vector& vmax) {
  if (!sizeFits(control_, u, false)) return false;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (!std::isfinite(u[i])) {
      reportFault(&control_, ErrorCode::InvalidArgument,
                  "control[%lld] = %g is not finite; the robot holds its state until the fault "
                  "is cleared",
                  static_cast<long long>(i), u[i]);
      return false;
    }
  }
  if (!sizeFits(lowerJl_, lower, true) || !sizeFits(upperJl_, upper, true) ||
      !sizeFits(upperVl_, vmax, true) || !sizeFits(state_, state_.value(), false) ||
      !sizeFits(velocity_, velocity_.value(), false)) {
    return false;
  }
  const Eigen::Index first = config_.floatingBase ? 6 : 0;
  for (Eigen::Index i = first; i < config_.nv; ++i) {
    if (lower.size() != 0 && upper.size() != 0 && lower[i] > upper[i]) {
      reportFault(&lowerJl_, ErrorCode::InvalidArgument, "lowerJl[%lld] = %g is above upperJl = %g",
                  static_cast<long long>(i), lower[i], upper[i]);
      return false;
    }
    if (vmax.size() != 0 && !(vmax[i] >= 0.0)) {
      reportFault(&upperVl_, ErrorCode::InvalidArgument, "upperVl[%lld] = %g must be >= 0",
                  static_cast<long long>(i), vmax[i]);
      return false;
    }
  }
  return true;
}

void Device::integrate(double dt, Time t) {
  const Vector& u = control_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& upper = upperJl_(t);
  const Vector& vmax = upperVl_(t);
  if (!checkInputs(u, lower, upper, vmax)) return;
  if (config_.control == ControlType::Acceleration) {
    v_ = velocity_.value() + dt * u;  // semi-implicit Euler: q moves with the new v
  } else {
    v_ = u;
  }
  saturateVelocity(vmax);
  q_ = state_.value();
  if (config_.floatingBase) {
    robotics::integrateRpyPose(q_.head<6>(), v_.head<6>(), dt);
  }
  integrateJoints(dt, lower, upper);
  if (!q_.allFinite() || !v_.allFinite()) {
    reportFault(nullptr, ErrorCode::InvalidArgument, "integration over %g s overflowed; state kept",
                dt);
    return;
  }
  state_.mutableValue() = q_;
  state_.commit(t);
  velocity_.mutableValue() = v_;
  velocity_.commit(t);
}

void Device::validate(ValidationContext& ctx) const {
  const auto check = [&](const Input<Vector>& in, bool allowEmpty) {
    const Vector* v = ValidationContext::known(in);
    if (v == nullptr || v->size() == config_.nv || (allowEmpty && v->size() == 0)) return;
    ctx.fail(in, "has size " + std::to_string(v->size()) + ", expected " +
                     std::to_string(config_.nv) + " (nv)" + (allowEmpty ? " or 0 (no limit)" : ""));
  };
  check(control_, false);
  check(lowerJl_, true);
  check(upperJl_, true);
  check(upperVl_, true);
}

void Device::saturateVelocity(const Vector& vmax) {
  if (vmax.size() == 0) return;
  for (Eigen::Index i = config_.floatingBase ? 6 : 0; i < config_.nv; ++i) {
    v_[i] = std::clamp(v_[i], -vmax[i], vmax[i]);
  }
}

void Device::integrateJoints(double dt, const Vector& lower, const Vector& upper) {
  for (Eigen::Index i = config_.floatingBase ? 6 : 0; i < config_.nv; ++i) {
    const double moved = q_[i] + dt * v_[i];
    double bounded = moved;
    if (lower.size() != 0) bounded = std::max(bounded, lower[i]);
    if (upper.size() != 0) bounded = std::min(bounded, upper[i]);
    q_[i] = bounded;
    // A joint stopped at a bound ends the step at rest.
    if (bounded != moved) v_[i] = 0.0;
  }
}

void Device::checkCommandSize(const Vector& v, const char* what) const {
  if (v.size() == config_.nv) return;
  throw Error(ErrorCode::InvalidArgument, std::string(what) + " has size " +
                                              std::to_string(v.size()) + ", expected " +
                                              std::to_string(config_.nv) + " (nv)");
}

void Device::setState(const Vector& q) {
  checkCommandSize(q, "state");
  state_.write(q, state_.time());
}

void Device::setVelocity(const Vector& v) {
  checkCommandSize(v, "velocity");
  velocity_.write(v, velocity_.time());
}

void Device::setRoot(const Homogeneous& pose) {
  if (!config_.floatingBase) {
    throw Error(ErrorCode::InvalidArgument, "setRoot needs a floating base (param floating_base)");
  }
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-9 || R.determinant() < 0.0 ||
      !pose.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    throw Error(ErrorCode::InvalidArgument,
                "setRoot: expected a rigid transform (orthonormal rotation, last row 0 0 0 1)");
  }
  Vector q = state_.value();
  q.head<3>() = pose.topRightCorner<3, 1>();
  q.segment<3>(3) = robotics::rotationToRpy(R, q[5]);
  state_.write(q, state_.time());
}

void Device::setControlType(const std::string& type) {
  config_.control = controlTypeFromName(type);
}

}  // namespace sot::device
