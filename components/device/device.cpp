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

[[noreturn]] void fault(const std::string& message) {
  throw Error(ErrorCode::InvalidArgument, message);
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
  q_ = config_.state;
  v_ = config_.velocity;
  state_.write(config_.state, kNever);
  velocity_.write(config_.velocity, kNever);
  // Until a controller is plugged, the robot is told to stand still.
  control_.setValue(Value(Vector(Vector::Zero(config_.state.size()))));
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

void Device::increment(double dt) {
  if (!(dt > 0.0)) fault("increment: dt must be > 0, got " + number(dt));
  integrate(dt, state_.time() == kNever ? 0 : state_.time() + 1);
}

void Device::checkSize(const Vector& v, const char* what, bool allowEmpty) const {
  if (v.size() == config_.nv || (allowEmpty && v.size() == 0)) return;
  fault(std::string(what) + " has size " + std::to_string(v.size()) + ", expected " +
        std::to_string(config_.nv) + " (nv)" + (allowEmpty ? " or 0 (no limit)" : ""));
}

void Device::checkInputs(const Vector& u, const Vector& lower, const Vector& upper,
                         const Vector& vmax) const {
  checkSize(u, "control", false);
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (!std::isfinite(u[i])) {
      fault("signal " + control_.fullName() + ": control[" + std::to_string(i) +
            "] = " + number(u[i]) +
            " is not finite; state kept, no integration until the fault is " + "cleared");
    }
  }
  checkSize(lower, "lowerJl", true);
  checkSize(upper, "upperJl", true);
  checkSize(vmax, "upperVl", true);
  checkSize(state_.value(), "state", false);
  checkSize(velocity_.value(), "velocity", false);
  const Eigen::Index first = config_.floatingBase ? 6 : 0;
  for (Eigen::Index i = first; i < config_.nv; ++i) {
    if (lower.size() != 0 && upper.size() != 0 && lower[i] > upper[i]) {
      fault("lowerJl[" + std::to_string(i) + "] = " + number(lower[i]) + " is above upperJl[" +
            std::to_string(i) + "] = " + number(upper[i]));
    }
    if (vmax.size() != 0 && !(vmax[i] >= 0.0)) {
      fault("upperVl[" + std::to_string(i) + "] = " + number(vmax[i]) + " must be >= 0");
    }
  }
}

void Device::integrate(double dt, Time t) {
  const Vector& u = control_(t);
  const Vector& lower = lowerJl_(t);
  const Vector& upper = upperJl_(t);
  const Vector& vmax = upperVl_(t);
  checkInputs(u, lower, upper, vmax);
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
    fault("integration over " + number(dt) + " s overflowed; state kept");
  }
  state_.mutableValue() = q_;
  state_.commit(t);
  velocity_.mutableValue() = v_;
  velocity_.commit(t);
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

void Device::setState(const Vector& q) {
  checkSize(q, "state", false);
  state_.write(q, state_.time());
}

void Device::setVelocity(const Vector& v) {
  checkSize(v, "velocity", false);
  velocity_.write(v, velocity_.time());
}

void Device::setRoot(const Homogeneous& pose) {
  if (!config_.floatingBase) fault("setRoot needs a floating base (param floating_base)");
  const Eigen::Matrix3d R = pose.topLeftCorner<3, 3>();
  const double off = (R.transpose() * R - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
  if (off > 1e-9 || R.determinant() < 0.0 ||
      !pose.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1))) {
    fault("setRoot: expected a rigid transform (orthonormal rotation, last row 0 0 0 1)");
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
