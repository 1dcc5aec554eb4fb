// The only translation unit that includes Simbody (through simbody_system.hpp; its target links
// sot_simbody, which undoes NDEBUG for it: see the dependency notes).
#include "simbody_engine.hpp"

#include <map>
#include <utility>

#include "simbody_system.hpp"

namespace sot::dynamics {

namespace {

using simbody_detail::MobilizedBody;
using simbody_detail::MobilizedBodyIndex;
using simbody_detail::Rotation;
using simbody_detail::toEigen;
using simbody_detail::toSim;
using simbody_detail::Transform;
using simbody_detail::Vec3;

constexpr double kGravity = 9.81;

class SimbodyEngine final : public Engine {
 public:
  SimbodyEngine(std::shared_ptr<const RobotModel> model, const std::string& urdfPath)
      : model_(std::move(model)) {
    const urdf::ModelInterfaceSharedPtr u = urdf::parseURDFFile(urdfPath);
    if (!u || !u->getRoot()) {
      throw Error(ErrorCode::InvalidArgument, urdfPath + ": urdfdom cannot read this URDF");
    }
    simbody_detail::SystemBuilder builder(*model_, *u, matter_);
    builder.build(urdfPath);
    // A URDF joint's frame is its child link's frame: every frame maps to a body, placed at
    // that body's origin (the native engine places them in its merged bodies instead).
    for (const Frame& f : model_->frames) {
      const urdf::JointConstSharedPtr j = u->getJoint(f.name);
      const auto link = builder.links.find(f.kind == Frame::Kind::Link ? f.name
                                           : j                         ? j->child_link_name
                                                                       : "");
      if (link == builder.links.end()) mismatch(urdfPath, f.name);
      frames_[{f.kind, f.name}] = link->second;
    }
    state_ = system_.realizeTopology();
    system_.realizeModel(state_);
    if (state_.getNU() != model_->nv ||
        state_.getNQ() != model_->nv + (model_->floatingBase ? 1 : 0)) {
      throw Error(ErrorCode::InvalidArgument,
                  urdfPath + ": the Simbody system does not match the model");
    }
    // The constant part of T (u = T v): each joint's speed is its v entry.
    T_ = Eigen::MatrixXd::Zero(model_->nv, model_->nv);
    for (const Joint& j : model_->joints) {
      if (j.type == JointType::FreeFlyer) {
        base_ = builder.links.at(model_->bodies.front().name);
        baseU_ = static_cast<int>(matter_.getMobilizedBody(base_).getFirstUIndex(state_));
        continue;
      }
      const auto found = builder.joints.find(j.name);
      if (found == builder.joints.end()) mismatch(urdfPath, j.name);
      const MobilizedBodyIndex b = found->second;
      jointBodies_.emplace_back(b, j.q);
      T_(static_cast<int>(matter_.getMobilizedBody(b).getFirstUIndex(state_)), j.q) = 1.0;
    }
    setPosition(Eigen::VectorXd::Zero(model_->nv));
  }

  const RobotModel& model() const override { return *model_; }

  void setPosition(const Eigen::VectorXd& q) override {
    checkSize(q, "q");
    // Simbody throws from realize() on a NaN in q: refuse it here, with a sot::Error.
    if (!q.allFinite()) throw Error(ErrorCode::InvalidArgument, "q is not finite");
    for (const auto& [body, index] : jointBodies_) {
      matter_.getMobilizedBody(body).setOneQ(state_, 0, q(index));
    }
    if (baseU_ >= 0) {
      // R = Rz(yaw) Ry(pitch) Rx(roll): a body-fixed z-y'-x'' sequence.
      Rotation r;
      r.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, q(5), SimTK::ZAxis, q(4),
                                            SimTK::YAxis, q(3), SimTK::XAxis);
      matter_.getMobilizedBody(base_).setQToFitTransform(state_,
                                                         Transform(r, Vec3(q(0), q(1), q(2))));
    }
    system_.realize(state_, SimTK::Stage::Position);
    if (baseU_ >= 0) {
      // Free's u = [angular; linear] velocity in Ground; v has them in the base frame, linear
      // first: u_angular = R v_angular, u_linear = R v_linear.
      baseR_ = toEigen(matter_.getMobilizedBody(base_).getBodyRotation(state_));
      T_.block<3, 3>(baseU_, 3) = baseR_;
      T_.block<3, 3>(baseU_ + 3, 0) = baseR_;
    }
  }

  Eigen::Isometry3d framePose(const Frame& frame) override {
    const Transform x = matter_.getMobilizedBody(bodyOf(frame)).getBodyTransform(state_);
    Eigen::Isometry3d out = Eigen::Isometry3d::Identity();
    out.linear() = toEigen(x.R());
    out.translation() = toEigen(x.p());
    return out;
  }

  void frameJacobian(const Frame& frame, JacobianFrame reference,
                     Eigen::Ref<Eigen::MatrixXd> J) override {
    const MobilizedBodyIndex b = bodyOf(frame);
    SimTK::Matrix js;
    matter_.calcFrameJacobian(state_, b, Vec3(0), js);
    const Eigen::MatrixXd sim = toEigen(js);  // rows [angular; linear], Ground axes
    Eigen::MatrixXd swapped(6, sim.cols());
    swapped << sim.bottomRows<3>(), sim.topRows<3>();
    J = swapped * T_;
    if (reference == JacobianFrame::WorldAligned) return;
    const Eigen::Matrix3d rt =
        toEigen(matter_.getMobilizedBody(b).getBodyRotation(state_)).transpose();
    J.topRows<3>() = rt * J.topRows<3>();
    J.bottomRows<3>() = rt * J.bottomRows<3>();
  }

  Eigen::Vector3d centerOfMass() override {
    return toEigen(matter_.calcSystemMassCenterLocationInGround(state_));
  }

  void comJacobian(Eigen::Ref<Eigen::MatrixXd> J) override {
    SimTK::Array_<MobilizedBodyIndex> bodies;
    SimTK::Array_<Vec3> stations;
    std::vector<double> masses;
    for (MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
      const MobilizedBody& body = matter_.getMobilizedBody(b);
      if (body.getBodyMass(state_) <= 0) continue;
      bodies.push_back(b);
      stations.push_back(body.getBodyMassCenterStation(state_));
      masses.push_back(body.getBodyMass(state_));
    }
    J.setZero();
    const double total = matter_.calcSystemMass(state_);
    if (bodies.empty() || total <= 0) return;
    SimTK::Matrix js;  // 3 rows per station, Ground axes
    matter_.calcStationJacobian(state_, bodies, stations, js);
    const Eigen::MatrixXd all = toEigen(js);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(3, all.cols());
    for (std::size_t i = 0; i < masses.size(); ++i) {
      sum += masses[i] * all.middleRows<3>(3 * static_cast<Eigen::Index>(i));
    }
    J = sum * T_ / total;
  }

  void massMatrix(Eigen::Ref<Eigen::MatrixXd> M) override {
    SimTK::Matrix m;
    matter_.calcM(state_, m);
    M = T_.transpose() * toEigen(m) * T_;
  }

  // u = T(q) v, so u' = T a + T' v. Only the base block of T varies, with R' = R [w]x (w the
  // base's angular velocity in its frame): (R w)' = R [w]x w + R w' = R w', and
  // (R v_lin)' = R (w x v_lin) + R a_lin. Hence T' v = [0; R (w x v_lin)] in Free's u slots.
  // The equations of motion M_sim u' + c_sim = tau_sim then become, with tau = T^T tau_sim
  // (the same power: tau_sim . u = tau . v), T^T M_sim T a + T^T (M_sim T' v + c_sim) = tau.
  void inverseDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& a,
                       Eigen::Ref<Eigen::VectorXd> tau) override {
    checkSize(a, "a");
    setVelocity(v);
    const SimTK::Vector udot = toSim(Eigen::VectorXd(T_ * a + velocityTerm(v)));
    // Gravity, the only force element with body forces, as Simbody applies it.
    system_.realize(state_, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& gravity =
        system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics);
    SimTK::Vector residual;
    matter_.calcResidualForceIgnoringConstraints(state_, SimTK::Vector(), gravity, udot, residual);
    tau = T_.transpose() * toEigen(residual);
  }

  // The inverse of the above: tau_sim = T^-T tau = T tau (T is orthogonal: rotations and a
  // permutation), then a = T^-1 (u' - T' v) = T^T (u' - T' v).
  void forwardDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                       Eigen::Ref<Eigen::VectorXd> a) override {
    checkSize(tau, "tau");
    setVelocity(v);
    applied_.setAllMobilityForces(state_, toSim(Eigen::VectorXd(T_ * tau)));
    system_.realize(state_, SimTK::Stage::Acceleration);
    const Eigen::VectorXd udot = toEigen(state_.getUDot());
    applied_.clearAllMobilityForces(state_);
    a = T_.transpose() * (udot - velocityTerm(v));
  }

  Vector6d centroidalMomentum(const Eigen::VectorXd& v) override {
    setVelocity(v);
    return momentum();
  }

  // Column k is the momentum of the k-th unit velocity: the momentum is linear in v.
  void centroidalMatrix(Eigen::Ref<Eigen::MatrixXd> A) override {
    for (int k = 0; k < model_->nv; ++k) {
      setSpeeds(T_.col(k));
      A.col(k) = momentum();
    }
  }

 private:
  void checkSize(const Eigen::VectorXd& x, const char* what) const {
    if (x.size() != model_->nv) {
      throw Error(ErrorCode::InvalidArgument, std::string(what) + " has size " +
                                                  std::to_string(x.size()) + ", expected " +
                                                  std::to_string(model_->nv));
    }
  }

  [[noreturn]] static void mismatch(const std::string& path, const std::string& name) {
    throw Error(ErrorCode::InvalidArgument,
                path + ": not the URDF of this model (no link or joint \"" + name + "\")");
  }

  MobilizedBodyIndex bodyOf(const Frame& frame) const {
    const auto it = frames_.find({frame.kind, frame.name});
    if (it == frames_.end()) {
      throw Error(ErrorCode::NotFound, "the Simbody model has no frame \"" + frame.name + "\"");
    }
    return it->second;
  }

  void setSpeeds(const Eigen::VectorXd& u) {
    state_.updU() = toSim(u);
    system_.realize(state_, SimTK::Stage::Velocity);
  }

  void setVelocity(const Eigen::VectorXd& v) {
    checkSize(v, "v");
    setSpeeds(T_ * v);
  }

  /// T' v (see inverseDynamics).
  Eigen::VectorXd velocityTerm(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(model_->nv);
    if (baseU_ >= 0) {
      const Eigen::Vector3d w = v.segment<3>(3);
      out.segment<3>(baseU_ + 3) = baseR_ * w.cross(v.head<3>());
    }
    return out;
  }

  /// Simbody's central momentum is [angular; linear]: reordered (linear; angular).
  Vector6d momentum() const {
    const SimTK::SpatialVec h = matter_.calcSystemCentralMomentum(state_);
    Vector6d out;
    out << toEigen(h[1]), toEigen(h[0]);
    return out;
  }

  std::shared_ptr<const RobotModel> model_;
  SimTK::MultibodySystem system_;
  SimTK::SimbodyMatterSubsystem matter_{system_};
  SimTK::GeneralForceSubsystem forces_{system_};
  SimTK::Force::UniformGravity gravity_{forces_, matter_, Vec3(0, 0, -kGravity)};
  SimTK::Force::DiscreteForces applied_{forces_, matter_};
  SimTK::State state_;
  std::map<std::pair<Frame::Kind, std::string>, MobilizedBodyIndex> frames_;
  std::vector<std::pair<MobilizedBodyIndex, int>> jointBodies_;  ///< body, its index in q and v
  MobilizedBodyIndex base_;
  int baseU_ = -1;  ///< Free's first u, or -1 with a fixed base
  Eigen::Matrix3d baseR_ = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd T_;  ///< u = T v
};

}  // namespace

std::unique_ptr<Engine> makeSimbodyEngine(std::shared_ptr<const RobotModel> model,
                                          const std::string& urdfPath) {
  return std::make_unique<SimbodyEngine>(std::move(model), urdfPath);
}

}  // namespace sot::dynamics
