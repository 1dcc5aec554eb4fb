// The only translation unit that includes Simbody (through simbody_system.hpp; its target links
// sot_simbody, which undoes NDEBUG for it: see the dependency notes).
#include "simbody_engine.hpp"

#include <map>
#include <set>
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

/// u = T v, between Simbody's mobility speeds u and the v of docs/conventions.md: a permutation of
/// the joint speeds and, with a free flyer, the base's rotation R (Free's u is [angular; linear] in
/// Ground, v's base part (linear, angular) in the base frame). T is orthogonal (T^-1 = T^T), and
/// applying it entry by entry costs O(nv) per vector, so that the conversions do not weigh on
/// the Simbody timings.
struct VelocityMap {
  std::vector<int> uOf;  ///< each joint speed's index in u (-1 for the base's six)
  int baseU = -1;        ///< Free's first u, or -1 with a fixed base
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();

  Eigen::VectorXd toU(const Eigen::VectorXd& v) const {
    Eigen::VectorXd u(v.size());
    for (std::size_t k = 0; k < uOf.size(); ++k) {
      if (uOf[k] >= 0) u(uOf[k]) = v(static_cast<Eigen::Index>(k));
    }
    if (baseU >= 0) {
      u.segment<3>(baseU) = R * v.segment<3>(3);
      u.segment<3>(baseU + 3) = R * v.head<3>();
    }
    return u;
  }

  /// T^T x, for x in u's order.
  Eigen::VectorXd toV(const Eigen::VectorXd& x) const {
    Eigen::VectorXd v(x.size());
    for (std::size_t k = 0; k < uOf.size(); ++k) {
      if (uOf[k] >= 0) v(static_cast<Eigen::Index>(k)) = x(uOf[k]);
    }
    if (baseU >= 0) {
      v.head<3>() = R.transpose() * x.segment<3>(baseU + 3);
      v.segment<3>(3) = R.transpose() * x.segment<3>(baseU);
    }
    return v;
  }

  /// Y T, for Y's columns in u's order.
  Eigen::MatrixXd columnsToV(const Eigen::MatrixXd& y) const {
    Eigen::MatrixXd out(y.rows(), y.cols());
    for (std::size_t k = 0; k < uOf.size(); ++k) {
      if (uOf[k] >= 0) out.col(static_cast<Eigen::Index>(k)) = y.col(uOf[k]);
    }
    if (baseU >= 0) {
      out.leftCols<3>() = y.middleCols<3>(baseU + 3) * R;
      out.middleCols<3>(3) = y.middleCols<3>(baseU) * R;
    }
    return out;
  }
};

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
      if (!model_->floatingBase && f.kind == Frame::Kind::Link && f.body == 0) {
        welded_.insert(link->second);
      }
    }
    state_ = system_.realizeTopology();
    system_.realizeModel(state_);
    if (state_.getNU() != model_->nv ||
        state_.getNQ() != model_->nv + (model_->floatingBase ? 1 : 0)) {
      throw Error(ErrorCode::InvalidArgument,
                  urdfPath + ": the Simbody system does not match the model");
    }
    map_.uOf.assign(static_cast<std::size_t>(model_->nv), -1);
    for (const Joint& j : model_->joints) {
      if (j.type == JointType::FreeFlyer) {
        base_ = builder.links.at(model_->bodies.front().name);
        map_.baseU = static_cast<int>(matter_.getMobilizedBody(base_).getFirstUIndex(state_));
        continue;
      }
      const auto found = builder.joints.find(j.name);
      if (found == builder.joints.end()) mismatch(urdfPath, j.name);
      const MobilizedBodyIndex b = found->second;
      jointBodies_.emplace_back(b, j.q);
      map_.uOf[static_cast<std::size_t>(j.q)] =
          static_cast<int>(matter_.getMobilizedBody(b).getFirstUIndex(state_));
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
    if (map_.baseU >= 0) {
      // R = Rz(yaw) Ry(pitch) Rx(roll): a body-fixed z-y'-x'' sequence.
      Rotation r;
      r.setRotationFromThreeAnglesThreeAxes(SimTK::BodyRotationSequence, q(5), SimTK::ZAxis, q(4),
                                            SimTK::YAxis, q(3), SimTK::XAxis);
      matter_.getMobilizedBody(base_).setQToFitTransform(state_,
                                                         Transform(r, Vec3(q(0), q(1), q(2))));
    }
    system_.realize(state_, SimTK::Stage::Position);
    if (map_.baseU >= 0) {
      map_.R = toEigen(matter_.getMobilizedBody(base_).getBodyRotation(state_));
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
    J = map_.columnsToV(swapped);
    if (reference == JacobianFrame::WorldAligned) return;
    const Eigen::Matrix3d rt =
        toEigen(matter_.getMobilizedBody(b).getBodyRotation(state_)).transpose();
    J.topRows<3>() = rt * J.topRows<3>();
    J.bottomRows<3>() = rt * J.bottomRows<3>();
  }

  // As the native engine (and Pinocchio), the links welded to the world do not count.
  Eigen::Vector3d centerOfMass() override {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double total = 0;
    for (MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
      if (welded_.count(b) != 0) continue;
      const MobilizedBody& body = matter_.getMobilizedBody(b);
      const double m = body.getBodyMass(state_);
      sum += m * toEigen(body.findStationLocationInGround(state_,
                                                          body.getBodyMassCenterStation(state_)));
      total += m;
    }
    return total > 0 ? Eigen::Vector3d(sum / total) : sum;
  }

  void comJacobian(Eigen::Ref<Eigen::MatrixXd> J) override {
    SimTK::Array_<MobilizedBodyIndex> bodies;
    SimTK::Array_<Vec3> stations;
    std::vector<double> masses;
    for (MobilizedBodyIndex b(1); b < matter_.getNumBodies(); ++b) {
      const MobilizedBody& body = matter_.getMobilizedBody(b);
      if (body.getBodyMass(state_) <= 0 || welded_.count(b) != 0) continue;
      bodies.push_back(b);
      stations.push_back(body.getBodyMassCenterStation(state_));
      masses.push_back(body.getBodyMass(state_));
    }
    J.setZero();
    double total = 0;
    for (const double m : masses) total += m;
    if (bodies.empty() || total <= 0) return;
    SimTK::Matrix js;  // 3 rows per station, Ground axes
    matter_.calcStationJacobian(state_, bodies, stations, js);
    const Eigen::MatrixXd all = toEigen(js);
    Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(3, all.cols());
    for (std::size_t i = 0; i < masses.size(); ++i) {
      sum += masses[i] * all.middleRows<3>(3 * static_cast<Eigen::Index>(i));
    }
    J = map_.columnsToV(sum) / total;
  }

  void massMatrix(Eigen::Ref<Eigen::MatrixXd> M) override {
    SimTK::Matrix m;
    matter_.calcM(state_, m);
    const Eigen::MatrixXd mt = map_.columnsToV(toEigen(m));  // M_sim T
    M = map_.columnsToV(mt.transpose()).transpose();         // T^T M_sim T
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
    const SimTK::Vector udot = toSim(Eigen::VectorXd(map_.toU(a) + velocityTerm(v)));
    // Gravity, the only force element with body forces, as Simbody applies it.
    system_.realize(state_, SimTK::Stage::Dynamics);
    const SimTK::Vector_<SimTK::SpatialVec>& gravity =
        system_.getRigidBodyForces(state_, SimTK::Stage::Dynamics);
    SimTK::Vector residual;
    matter_.calcResidualForceIgnoringConstraints(state_, SimTK::Vector(), gravity, udot, residual);
    tau = map_.toV(toEigen(residual));
  }

  // The inverse of the above: tau_sim = T^-T tau = T tau (T is orthogonal: rotations and a
  // permutation), then a = T^-1 (u' - T' v) = T^T (u' - T' v).
  void forwardDynamics(const Eigen::VectorXd& v, const Eigen::VectorXd& tau,
                       Eigen::Ref<Eigen::VectorXd> a) override {
    checkSize(tau, "tau");
    setVelocity(v);
    applied_.setAllMobilityForces(state_, toSim(map_.toU(tau)));
    system_.realize(state_, SimTK::Stage::Acceleration);
    const Eigen::VectorXd udot = toEigen(state_.getUDot());
    applied_.clearAllMobilityForces(state_);
    a = map_.toV(udot - velocityTerm(v));
  }

  Vector6d centroidalMomentum(const Eigen::VectorXd& v) override {
    setVelocity(v);
    return momentum();
  }

  // Column k is the momentum of the k-th unit velocity: the momentum is linear in v.
  void centroidalMatrix(Eigen::Ref<Eigen::MatrixXd> A) override {
    for (int k = 0; k < model_->nv; ++k) {
      setSpeeds(map_.toU(Eigen::VectorXd::Unit(model_->nv, k)));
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
    setSpeeds(map_.toU(v));
  }

  /// T' v (see inverseDynamics).
  Eigen::VectorXd velocityTerm(const Eigen::VectorXd& v) const {
    Eigen::VectorXd out = Eigen::VectorXd::Zero(model_->nv);
    if (map_.baseU >= 0) {
      const Eigen::Vector3d w = v.segment<3>(3);
      out.segment<3>(map_.baseU + 3) = map_.R * w.cross(v.head<3>());
    }
    return out;
  }

  /// Simbody's central momentum is [angular; linear] about the centre of mass of every body:
  /// reordered (linear; angular), the moment taken about the centre of mass of the moving bodies
  /// (they differ for a fixed base, whose welded links do not count).
  Vector6d momentum() {
    const SimTK::SpatialVec h = matter_.calcSystemCentralMomentum(state_);
    const Eigen::Vector3d all = toEigen(matter_.calcSystemMassCenterLocationInGround(state_));
    Vector6d out;
    out << toEigen(h[1]), toEigen(h[0]);
    out.tail<3>() += (all - centerOfMass()).cross(out.head<3>().eval());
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
  std::set<MobilizedBodyIndex> welded_;  ///< links welded to the world (fixed base)
  std::vector<std::pair<MobilizedBodyIndex, int>> jointBodies_;  ///< body, its index in q and v
  MobilizedBodyIndex base_;
  VelocityMap map_;
};

}  // namespace

std::unique_ptr<Engine> makeSimbodyEngine(std::shared_ptr<const RobotModel> model,
                                          const std::string& urdfPath) {
  return std::make_unique<SimbodyEngine>(std::move(model), urdfPath);
}

}  // namespace sot::dynamics
