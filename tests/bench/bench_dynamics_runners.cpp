// The engines of the dynamics benchmark: the Engine interface (native, Simbody), the native
// free functions, and KDL.
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>

#include <engine.hpp>
#include <kinematics.hpp>
#include <rigid_body_dynamics.hpp>
#include <simbody_engine.hpp>

#include "bench_dynamics.hpp"
#include "kdl_tree.hpp"

namespace sot::bench {

namespace {

using Matrix6d = Eigen::Matrix<double, 6, 6>;

/// Any sot::dynamics::Engine: the native one, the Simbody twin.
class EngineRunner final : public Runner {
 public:
  EngineRunner(const Robot& robot, std::unique_ptr<dyn::Engine> engine)
      : robot_(robot), e_(std::move(engine)), out_(robot.model->nv) {}

  bool can(Part part) const override { return part != Part::FkSolver; }
  const Outputs& out() const override { return out_; }

  void run(Part part, const Eigen::VectorXd& q, const Eigen::VectorXd& v) override {
    e_->setPosition(q);
    switch (part) {
      case Part::Fk:
      case Part::FkSolver:
        break;
      case Part::OpPoints:
        opPoints();
        break;
      case Part::Com:
        com();
        break;
      case Part::Mass:
        e_->massMatrix(out_.M);
        break;
      case Part::Nle:
        e_->inverseDynamics(v, out_.zero, out_.nle);
        break;
      case Part::Update:
        opPoints();
        com();
        e_->massMatrix(out_.M);
        e_->inverseDynamics(v, out_.zero, out_.nle);
        break;
    }
  }

 private:
  void opPoints() {
    for (std::size_t k = 0; k < 4; ++k) {
      out_.pose[k] = e_->framePose(*robot_.opPoints[k]);
      e_->frameJacobian(*robot_.opPoints[k], dyn::JacobianFrame::Local, out_.J[k]);
    }
  }
  void com() {
    out_.com = e_->centerOfMass();
    e_->comJacobian(out_.Jcom);
  }

  const Robot& robot_;
  std::unique_ptr<dyn::Engine> e_;
  Outputs out_;
};

/// The native algorithms through the free functions, with kinematics alone where enough.
class FreeRunner final : public Runner {
 public:
  explicit FreeRunner(const Robot& robot)
      : robot_(robot), m_(*robot.model), data_(m_), out_(m_.nv) {}

  bool can(Part part) const override { return part != Part::FkSolver; }
  const Outputs& out() const override { return out_; }

  void run(Part part, const Eigen::VectorXd& q, const Eigen::VectorXd& v) override {
    switch (part) {
      case Part::Fk:
      case Part::FkSolver:
        dyn::forwardKinematics(m_, data_.kin, q);
        break;
      case Part::OpPoints:
        dyn::forwardKinematics(m_, data_.kin, q);
        opPoints();
        break;
      case Part::Com:
        dyn::forwardKinematics(m_, data_.kin, q);
        com();
        break;
      case Part::Mass:
        dyn::updateTransforms(m_, data_, q);
        dyn::crba(m_, data_, out_.M);
        break;
      case Part::Nle:
        dyn::updateTransforms(m_, data_, q);
        dyn::rnea(m_, data_, v, out_.zero, out_.nle);
        break;
      case Part::Update:
        dyn::updateTransforms(m_, data_, q);
        opPoints();
        com();
        dyn::crba(m_, data_, out_.M);
        dyn::rnea(m_, data_, v, out_.zero, out_.nle);
        break;
    }
  }

 private:
  void opPoints() {
    for (std::size_t k = 0; k < 4; ++k) {
      out_.pose[k] = dyn::framePose(data_.kin, *robot_.opPoints[k]);
      dyn::frameJacobian(m_, data_.kin, *robot_.opPoints[k], out_.J[k], true);
    }
  }
  void com() {
    out_.com = dyn::centerOfMass(m_, data_.kin);
    dyn::comJacobian(m_, data_.kin, out_.Jcom);
  }

  const Robot& robot_;
  const dyn::RobotModel& m_;
  dyn::DynamicsData data_;
  Outputs out_;
};

/// KDL's solvers on the tree of kdl_tree.hpp. KDL has no free flyer, no CoM, no CoM Jacobian
/// and no mass matrix for trees (ChainDynParam is for chains): the CoM is summed from the
/// segments' poses, its Jacobian from every massive segment's TreeJntToJacSolver Jacobian moved
/// to its centre of mass, and M column by column from nv calls of TreeIdSolver_RNE (no gravity,
/// zero velocity, unit accelerations).
class KdlRunner final : public Runner {
 public:
  explicit KdlRunner(const Robot& robot)
      : robot_(robot),
        kdl_(*robot.model, {robot.opPoints.begin(), robot.opPoints.end()}),
        fk_(kdl_.tree),
        jac_(kdl_.tree),
        rne_(kdl_.tree, KDL::Vector(0, 0, -9.81)),
        rneNoGravity_(kdl_.tree, KDL::Vector::Zero()),
        q_(kdl_.nj),
        qd_(kdl_.nj),
        qdd_(kdl_.nj),
        zero_(kdl_.nj),
        tau_(kdl_.nj),
        jacobian_(kdl_.nj),
        jcom_(kdl_.nj),
        poses_(kdl_.walk.size()),
        Mkdl_(kdl_.nj, kdl_.nj),
        out_(robot.model->nv) {
    for (const dyn::Frame* f : robot.opPoints)
      opSegments_.push_back(sot::bench::frameSegmentName(*f));
    for (std::size_t i = 0; i < robot.model->bodies.size(); ++i) {
      const dyn::Body& b = robot.model->bodies[i];
      if (b.inertia.mass > 0) massive_.push_back(i);
    }
  }

  bool can(Part) const override { return true; }
  const Outputs& out() const override { return out_; }

  void run(Part part, const Eigen::VectorXd& q, const Eigen::VectorXd& v) override {
    sot::bench::toKdlPositions(kdl_, q, q_);
    B_ = sot::bench::baseVelocityMap(kdl_, q);
    switch (part) {
      case Part::Fk:
        walk();
        break;
      case Part::FkSolver:
        for (std::size_t i = 0; i < kdl_.bodySegment.size(); ++i) {
          fk_.JntToCart(q_, poses_[static_cast<std::size_t>(kdl_.bodyWalk[i])],
                        kdl_.bodySegment[i]);
        }
        break;
      case Part::OpPoints:
        opPoints();
        break;
      case Part::Com:
        walk();
        com();
        break;
      case Part::Mass:
        mass();
        break;
      case Part::Nle:
        nle(q, v);
        break;
      case Part::Update:
        walk();
        opPoints();
        com();
        mass();
        nle(q, v);
        break;
    }
  }

 private:
  /// Every segment's pose, parents first, from Segment::pose: KDL's forward kinematics of the
  /// whole tree (TreeFkSolverPos_recursive walks to the root again for each segment).
  void walk() {
    for (std::size_t i = 0; i < kdl_.walk.size(); ++i) {
      const KDL::TreeElement& e = *kdl_.walk[i];
      const KDL::Frame local =
          e.segment.pose(e.segment.getJoint().getType() == KDL::Joint::Fixed ? 0.0 : q_(e.q_nr));
      const int p = kdl_.walkParent[i];
      poses_[i] = p < 0 ? local : poses_[static_cast<std::size_t>(p)] * local;
    }
  }

  void opPoints() {
    for (std::size_t k = 0; k < 4; ++k) {
      KDL::Frame pose;
      fk_.JntToCart(q_, pose, opSegments_[k]);
      jac_.JntToJac(q_, jacobian_, opSegments_[k]);
      jacobian_.changeBase(pose.M.Inverse());  // world axes -> the op-point's own
      sot::bench::fromKdlJacobian(kdl_, B_, jacobian_, 6, out_.J[k]);
      out_.pose[k] = sot::bench::toEigen(pose);
    }
  }

  /// After walk().
  void com() {
    const dyn::RobotModel& m = *robot_.model;
    KDL::Vector sum = KDL::Vector::Zero();
    jcom_.data.setZero();
    for (std::size_t i : massive_) {
      const KDL::Frame& pose = poses_[static_cast<std::size_t>(kdl_.bodyWalk[i])];
      const KDL::RigidBodyInertia& I =
          kdl_.walk[static_cast<std::size_t>(kdl_.bodyWalk[i])]->segment.getInertia();
      sum += I.getMass() * (pose * I.getCOG());
      jac_.JntToJac(q_, jacobian_, kdl_.bodySegment[i]);
      jacobian_.changeRefPoint(pose.M * I.getCOG());
      jcom_.data.topRows<3>() += (I.getMass() / m.totalMass) * jacobian_.data.topRows<3>();
    }
    sum = sum / m.totalMass;
    out_.com = Eigen::Vector3d(sum.x(), sum.y(), sum.z());
    sot::bench::fromKdlJacobian(kdl_, B_, jcom_, 3, out_.Jcom);
  }

  void mass() {
    qdd_.data.setZero();
    for (unsigned k = 0; k < kdl_.nj; ++k) {
      qdd_(k) = 1.0;
      rneNoGravity_.CartToJnt(q_, zero_, qdd_, noWrench_, tau_);
      Mkdl_.col(k) = tau_.data;
      qdd_(k) = 0.0;
    }
    sot::bench::fromKdlMassMatrix(kdl_, B_, Mkdl_, out_.M);
  }

  void nle(const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
    sot::bench::toKdlVelocities(kdl_, B_, v, qd_);
    sot::bench::toKdlBiasAccelerations(kdl_, B_, q, v, qdd_);
    rne_.CartToJnt(q_, qd_, qdd_, noWrench_, tau_);
    sot::bench::fromKdlForces(kdl_, B_, tau_, out_.nle);
  }

  const Robot& robot_;
  const sot::bench::KdlModel kdl_;  // before the solvers: TreeIdSolver_RNE keeps a reference
  KDL::TreeFkSolverPos_recursive fk_;
  KDL::TreeJntToJacSolver jac_;
  KDL::TreeIdSolver_RNE rne_, rneNoGravity_;
  KDL::JntArray q_, qd_, qdd_, zero_, tau_;
  KDL::Jacobian jacobian_, jcom_;
  KDL::WrenchMap noWrench_;
  std::vector<KDL::Frame> poses_;
  Eigen::MatrixXd Mkdl_;
  Matrix6d B_ = Matrix6d::Identity();
  std::vector<std::string> opSegments_;
  std::vector<std::size_t> massive_;
  Outputs out_;
};

}  // namespace

std::vector<EngineKind> engineKinds() {
  std::vector<EngineKind> kinds = {
      {"native",
       [](const Robot& r) {
         return std::make_unique<EngineRunner>(r, dyn::makeNativeEngine(r.model));
       }},
      {"free", [](const Robot& r) { return std::make_unique<FreeRunner>(r); }},
      {"kdl", [](const Robot& r) { return std::make_unique<KdlRunner>(r); }},
  };
  kinds.push_back({"simbody", [](const Robot& r) {
                     return std::make_unique<EngineRunner>(r,
                                                           dyn::makeSimbodyEngine(r.model, r.urdf));
                   }});
  return kinds;
}

}  // namespace sot::bench
