#include "direct_humanoid.hpp"

#include <algorithm>
#include <cmath>
#include <lie.hpp>
#include <robotics/lie.hpp>
#include <rotation.hpp>
#include <sot/error.hpp>
#include <string>

namespace sot::bench {

namespace {

/// Dynamic writes the largest double for unbounded joints; the SOT reads beyond 1e30 as none.
bool bounded(double v) { return std::isfinite(v) && std::abs(v) < 1e30; }

const Value peek(const Graph& g, const std::string& signal) { return g.pool.signal(signal).peek(); }

/// The optical axes (x right, y down, z forward) of an x-forward, z-up camera frame.
Eigen::Matrix3d xForwardAxes() {
  Eigen::Matrix3d a;
  a << 0.0, 0.0, 1.0, -1.0, 0.0, 0.0, 0.0, -1.0, 0.0;
  return a;
}

constexpr double kMinDepth = 0.01;
constexpr Eigen::Index kFreeFlyer = 6;

}  // namespace

DirectHumanoid::DirectHumanoid(const Graph& graph) {
  readConstants(graph);
  const Eigen::Index nv = model_->nv;
  for (auto& j : jq_) j.setZero(6, nv);
  jcom_.setZero(3, nv);
  u_.setZero(nv);
  v_.setZero(nv);
  target_.setZero(6);
  targetDot_.setZero(6);
  targetPose_.setIdentity();
  const Eigen::Index rows[] = {6, 6, 2, 3, 2, nv - kFreeFlyer};
  for (std::size_t i = 0; i < levelsData_.size(); ++i) {
    levelsData_[i].J.setZero(rows[i], nv);
    levelsData_[i].task.setZero(rows[i]);
  }
  levelsData_[5].J.rightCols(nv - kFreeFlyer).setIdentity();  // the posture's Jacobian
  limitRows_ = Matrix::Identity(nv, nv);
  limitLower_.setZero(nv);
  limitUpper_.setZero(nv);
  levels_.push_back(solver::Level::bounds(limitRows_, limitLower_, limitUpper_));
  for (const Task& t : levelsData_) levels_.push_back(solver::Level::equality(t.J, t.task));
  solver_.setDimension(nv);
}

void DirectHumanoid::readConstants(const Graph& g) {
  const Entity& dynamic = g.pool.entity("dynamic");
  dynamics::ModelOptions options;
  options.floatingBase = dynamic.currentParams().getBool("floating_base");
  model_ = std::make_shared<const dynamics::RobotModel>(
      dynamics::loadUrdfFile(dynamic.currentParams().getString("urdf"), options));
  engine_ = dynamics::makeNativeEngine(model_);
  const char* frames[] = {"l_sole", "r_sole", "r_wrist", "gaze"};
  for (int i = 0; i < kOpPoints; ++i) {
    frames_[static_cast<std::size_t>(i)] = model_->findFrame(frames[i]);
    if (frames_[static_cast<std::size_t>(i)] == nullptr) {
      throw Error(ErrorCode::NotFound, std::string("the model has no frame ") + frames[i]);
    }
  }
  period_ = g.period;
  damping_ = peek(g, "sot.damping").asDouble();
  gainFoot_ = peek(g, "left_foot.controlGain").asDouble();
  gainCom_ = peek(g, "com.controlGain").asDouble();
  gainHand_ = peek(g, "right_hand.controlGain").asDouble();
  gainGaze_ = peek(g, "gaze.controlGain").asDouble();
  gainPosture_ = peek(g, "posture.controlGain").asDouble();
  const Params target = g.pool.entity("target").currentParams();
  amplitude_ = target.getVector("amplitude");
  phase_ = target.getVector("phase");
  offset_ = target.getVector("offset");
  omega_ = target.getDouble("omega");
  leftRef_ = peek(g, "left_foot_feature.reference").asHomogeneous();
  rightRef_ = peek(g, "right_foot_feature.reference").asHomogeneous();
  comRef_ = peek(g, "com_feature.reference").asVector();
  posture_ = peek(g, "posture_feature.posture").asVector();
  lower_ = peek(g, "dynamic.lowerJl").asVector();
  upper_ = peek(g, "dynamic.upperJl").asVector();
  vmax_ = peek(g, "dynamic.upperVl").asVector();
  q_ = peek(g, "device.state").asVector();
}

void DirectHumanoid::tick(std::int64_t k) {
  prepare(k);
  solve();
  integrate();
}

void DirectHumanoid::prepare(std::int64_t k) {
  sampleTarget(static_cast<double>(k) * period_);
  kinematics();
  tasks();
  buildLimits();
}

void DirectHumanoid::solve() {
  solver_.options().damping = damping_;
  u_ = solver_.solve(levels_);
}

void DirectHumanoid::sampleTarget(double t) {
  for (Eigen::Index i = 0; i < target_.size(); ++i) {
    const double angle = omega_ * t + phase_(i);
    target_(i) = offset_(i) + amplitude_(i) * std::sin(angle);
    targetDot_(i) = amplitude_(i) * omega_ * std::cos(angle);
  }
  targetPose_.topLeftCorner<3, 3>() = operators::rpyToRotation(target_.tail<3>());
  targetPose_.topRightCorner<3, 1>() = target_.head<3>();
}

void DirectHumanoid::kinematics() {
  engine_->setPosition(q_);
  for (std::size_t i = 0; i < frames_.size(); ++i) {
    pose_[i] = engine_->framePose(*frames_[i]).matrix();
    engine_->frameJacobian(*frames_[i], dynamics::JacobianFrame::Local, jq_[i]);
  }
  com_ = engine_->centerOfMass();
  engine_->comJacobian(jcom_);
}

void DirectHumanoid::tasks() {
  footTask(LeftFoot, leftRef_, levelsData_[0]);
  footTask(RightFoot, rightRef_, levelsData_[1]);
  Task& com = levelsData_[2];
  com.J = jcom_.topRows<2>();
  com.task = -gainCom_ * (com_ - comRef_).head<2>();
  handTask();
  gazeTask();
  Task& posture = levelsData_[5];
  const Eigen::Index joints = q_.size() - kFreeFlyer;
  posture.task = -gainPosture_ * (q_.tail(joints) - posture_.tail(joints));
}

void DirectHumanoid::footTask(OpPoint p, const Homogeneous& reference, Task& out) {
  features::PoseError pe;
  features::poseError(pose_[p], reference, pe, true);
  out.J.noalias() = pe.dCurrent * jq_[p];
  out.task = -gainFoot_ * pe.error;
}

void DirectHumanoid::handTask() {
  features::PoseError pe;
  features::poseError(pose_[RightHand], targetPose_, pe, true);
  Task& hand = levelsData_[3];
  hand.J.noalias() = pe.dCurrent.topRows<3>() * jq_[RightHand];
  const Eigen::Vector3d errordot = pe.dDesired.topRows<3>() * targetDot_.head<6>();
  hand.task = -gainHand_ * pe.error.head<3>() - errordot;
}

void DirectHumanoid::gazeTask() {
  // The graph's gaze target goes through MatrixHomoToPoseRollPitchYaw and a selection of its
  // translation: the roll-pitch-yaw is computed there, so here too.
  const Homogeneous& hand = pose_[RightHand];
  handPose_ << hand.topRightCorner<3, 1>(), operators::rotationToRpy(hand.topLeftCorner<3, 3>());
  const Eigen::Vector3d handPosition = handPose_.head<3>();
  const Homogeneous& m = pose_[Gaze];
  const Eigen::Matrix3d axes = xForwardAxes();
  const Eigen::Matrix3d r = m.topLeftCorner<3, 3>() * axes;
  const Eigen::Vector3d p = r.transpose() * (handPosition - m.topRightCorner<3, 1>());
  Task& gaze = levelsData_[4];
  if (!(p.z() > kMinDepth)) {
    gaze.J.setZero();
    gaze.task.setZero();
    return;
  }
  const double z = p.z(), x = p.x() / z, y = p.y() / z;
  Eigen::Matrix<double, 2, 6> l;
  l << -1.0 / z, 0.0, x / z, x * y, -(1.0 + x * x), y,  //
      0.0, -1.0 / z, y / z, 1.0 + y * y, -x * y, -x;
  Eigen::Matrix<double, 2, 6> la;
  la.leftCols<3>() = l.leftCols<3>() * axes.transpose();
  la.rightCols<3>() = l.rightCols<3>() * axes.transpose();
  gaze.J.noalias() = la * jq_[Gaze];
  gaze.task << -gainGaze_ * x, -gainGaze_ * y;
}

void DirectHumanoid::buildLimits() {
  for (Eigen::Index j = 0; j < q_.size(); ++j) {
    double lo = -solver::kInfinity;
    double hi = solver::kInfinity;
    if (bounded(lower_(j))) lo = (lower_(j) - q_(j)) / period_;
    if (bounded(upper_(j))) hi = (upper_(j) - q_(j)) / period_;
    if (bounded(vmax_(j))) {
      const double v = std::abs(vmax_(j));
      lo = std::max(lo, -v);
      hi = std::min(hi, v);
      if (lo > hi) lo = hi = lo > v ? v : -v;
    }
    limitLower_(j) = lo;
    limitUpper_(j) = hi;
  }
}

void DirectHumanoid::integrate() {
  v_ = u_;
  Vector& v = v_;
  for (Eigen::Index i = kFreeFlyer; i < v.size(); ++i) v(i) = std::clamp(v(i), -vmax_(i), vmax_(i));
  robotics::integrateRpyPose(q_.head<6>(), v.head<6>(), period_);
  for (Eigen::Index i = kFreeFlyer; i < q_.size(); ++i) {
    q_(i) = std::min(std::max(q_(i) + period_ * v(i), lower_(i)), upper_(i));
  }
}

}  // namespace sot::bench
