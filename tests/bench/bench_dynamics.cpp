// The dynamics engine against KDL and the Simbody twin, per part of the control-side update, on
// the humanoids we have: TALOS from the robots corpus (floating base, 38 DoF) and the project's
// adult humanoid (robots/adult_humanoid/); each is skipped when absent. Every part starts from
// q (and v), so each engine does the whole work for that output:
//
//   fk        the world pose of every body
//   oppoints  the poses of the 4 limb op-points and their 6 x nv Jacobians (local frame)
//   com       the centre of mass and its 3 x nv Jacobian
//   mass      the joint-space inertia matrix M(q)
//   nle       the nonlinear effects b(q, v) = RNEA(q, v, 0)
//   update    all of the above for one configuration, as the Dynamic entity computes it
//
// Engines: `native` is makeNativeEngine (through the Engine interface: setPosition, then the
// queries), `free` the same algorithms through the free functions (forwardKinematics alone
// where the kinematics suffice, updateTransforms before crba and rnea), `kdl` KDL 1.5 on a tree
// built from the same model (kdl_tree.hpp), its results converted to the contract's conventions
// inside the timed loop, and `simbody` makeSimbodyEngine when components/dynamics/
// simbody_engine.hpp exists (SOT_BENCH_SIMBODY). Before timing, a check requires every engine
// to agree with the native one on what is timed (op-point poses and Jacobians to 1e-9, and the
// CoM, its Jacobian, M and b); the benchmark aborts otherwise.
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeidsolver_recursive_newton_euler.hpp>
#include <kdl/treejnttojacsolver.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include <engine.hpp>
#include <kinematics.hpp>
#include <rigid_body_dynamics.hpp>
#include <robot_model.hpp>

#include "collecting_reporter.hpp"
#include "kdl_tree.hpp"

#include <simbody_engine.hpp>
#include <simbody_physical_copy.hpp>
#include <test_models.hpp>

using sot::bench::CollectingReporter;

namespace {

namespace dyn = sot::dynamics;
using Matrix6d = Eigen::Matrix<double, 6, 6>;

constexpr int kConfigs = 64;  ///< seeded configurations, cycled through by every benchmark
constexpr double kTolerance = 1e-9;

// ---------------------------------------------------------------------------------------------
// Robots

struct Robot {
  std::string label;
  std::string urdf;
  std::shared_ptr<const dyn::RobotModel> model;
  std::array<const dyn::Frame*, 4> opPoints{};  ///< left wrist, right wrist, left, right ankle
  std::vector<Eigen::VectorXd> q, v;
};

const char* const kOpPointNames[4] = {"left wrist", "right wrist", "left ankle", "right ankle"};

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int depth(const dyn::RobotModel& m, int body) {
  int d = 0;
  for (int b = body; b >= 0; b = m.bodies[static_cast<std::size_t>(b)].parent) ++d;
  return d;
}

/// The limbs' op-points a robot file (robot.json beside the URDF) declares, "" where it does not.
std::array<std::string, 4> declaredOpPoints(const std::filesystem::path& urdf) {
  std::array<std::string, 4> names;
  const std::filesystem::path file = urdf.parent_path() / "robot.json";
  if (!std::filesystem::exists(file)) return names;
  const char* const keys[4] = {"left-wrist", "right-wrist", "left-ankle", "right-ankle"};
  try {
    std::ifstream in(file);
    const nlohmann::json j = nlohmann::json::parse(in);
    const nlohmann::json& ops = j.at("op_points");
    for (std::size_t k = 0; k < 4; ++k) {
      if (ops.contains(keys[k]) && ops[keys[k]].is_string()) names[k] = ops[keys[k]];
    }
  } catch (const std::exception& e) {
    std::printf("%s: %s, op-points guessed from frame names\n", file.string().c_str(), e.what());
  }
  return names;
}

/// The op-point frame of one limb: the one the robot file declares, else a known name (TALOS's
/// as sot-talos names them), else the deepest frame whose name says the side and the limb.
const dyn::Frame* pickOpPoint(const dyn::RobotModel& m, int which, const std::string& declared) {
  if (const dyn::Frame* f = declared.empty() ? nullptr : m.findFrame(declared)) return f;
  static const std::vector<std::vector<std::string>> known = {
      {"arm_left_7_joint", "left_wrist", "l_wrist", "left_wrist_joint", "l_wrist_joint",
       "left_hand", "l_hand"},
      {"arm_right_7_joint", "right_wrist", "r_wrist", "right_wrist_joint", "r_wrist_joint",
       "right_hand", "r_hand"},
      {"leg_left_6_joint", "left_ankle", "l_ankle", "left_ankle_joint", "l_ankle_joint",
       "left_sole", "l_sole", "left_foot", "l_foot"},
      {"leg_right_6_joint", "right_ankle", "r_ankle", "right_ankle_joint", "r_ankle_joint",
       "right_sole", "r_sole", "right_foot", "r_foot"}};
  for (const std::string& name : known[static_cast<std::size_t>(which)]) {
    if (const dyn::Frame* f = m.findFrame(name)) return f;
  }
  const bool left = which % 2 == 0;
  const std::vector<std::string> limbs = which < 2
                                             ? std::vector<std::string>{"wrist", "hand"}
                                             : std::vector<std::string>{"ankle", "sole", "foot"};
  const dyn::Frame* best = nullptr;
  int bestDepth = -1;
  for (const dyn::Frame& f : m.frames) {
    const std::string n = lower(f.name);
    const bool side = n.find(left ? "left" : "right") != std::string::npos ||
                      n.rfind(left ? "l_" : "r_", 0) == 0 ||
                      n.find(left ? "_l_" : "_r_") != std::string::npos;
    const bool limb = std::any_of(limbs.begin(), limbs.end(), [&](const std::string& l) {
      return n.find(l) != std::string::npos;
    });
    if (!side || !limb) continue;
    const int d = depth(m, f.body);
    if (d > bestDepth) {
      best = &f;
      bestDepth = d;
    }
  }
  return best;
}

std::optional<Robot> loadRobot(const std::string& label, const std::filesystem::path& urdf,
                               const dyn::ModelOptions& options) {
  if (!std::filesystem::exists(urdf)) {
    std::printf("%s: %s absent, skipped\n", label.c_str(), urdf.string().c_str());
    return std::nullopt;
  }
  Robot r;
  r.label = label;
  r.urdf = urdf.string();
  try {
    r.model = std::make_shared<const dyn::RobotModel>(dyn::loadUrdfFile(r.urdf, options));
  } catch (const std::exception& e) {
    std::printf("%s: %s does not load, skipped:\n%s\n", label.c_str(), r.urdf.c_str(), e.what());
    return std::nullopt;
  }
  const std::array<std::string, 4> declared = declaredOpPoints(urdf);
  for (int k = 0; k < 4; ++k) {
    r.opPoints[static_cast<std::size_t>(k)] =
        pickOpPoint(*r.model, k, declared[static_cast<std::size_t>(k)]);
    if (r.opPoints[static_cast<std::size_t>(k)] == nullptr) {
      std::printf("%s: no frame for the %s, skipped\n", label.c_str(), kOpPointNames[k]);
      return std::nullopt;
    }
  }
  unsigned seed = 20240601;
  for (int i = 0; i < kConfigs; ++i) {
    r.q.push_back(dyn::robots::randomConfiguration(*r.model, seed));
    r.v.push_back(dyn::robots::randomVelocity(*r.model, seed));
  }
  std::printf("%s: %s, nv %d, %zu bodies, op-points", label.c_str(), r.urdf.c_str(), r.model->nv,
              r.model->bodies.size());
  for (const dyn::Frame* f : r.opPoints) std::printf(" %s", f->name.c_str());
  std::printf("\n");
  return r;
}

// ---------------------------------------------------------------------------------------------
// What every engine computes, into the same buffers

struct Outputs {
  explicit Outputs(int nv) : Jcom(3, nv), M(nv, nv), nle(nv), zero(Eigen::VectorXd::Zero(nv)) {
    for (Eigen::MatrixXd& j : J) j.resize(6, nv);
  }
  std::array<Eigen::Isometry3d, 4> pose;
  std::array<Eigen::MatrixXd, 4> J;
  Eigen::Vector3d com;
  Eigen::MatrixXd Jcom;
  Eigen::MatrixXd M;
  Eigen::VectorXd nle;
  Eigen::VectorXd zero;
};

enum class Part { Fk, FkSolver, OpPoints, Com, Mass, Nle, Update };
constexpr std::array<Part, 7> kParts = {Part::Fk,   Part::FkSolver, Part::OpPoints, Part::Com,
                                        Part::Mass, Part::Nle,      Part::Update};

const char* partName(Part p) {
  switch (p) {
    case Part::Fk:
      return "fk";
    case Part::FkSolver:
      return "fk_solver";
    case Part::OpPoints:
      return "oppoints";
    case Part::Com:
      return "com";
    case Part::Mass:
      return "mass";
    case Part::Nle:
      return "nle";
    case Part::Update:
      return "update";
  }
  return "?";
}

/// A way of computing the parts (`can` says which), into out().
class Runner {
 public:
  virtual ~Runner() = default;
  virtual bool can(Part part) const = 0;
  virtual void run(Part part, const Eigen::VectorXd& q, const Eigen::VectorXd& v) = 0;
  virtual const Outputs& out() const = 0;
};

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

// ---------------------------------------------------------------------------------------------
// Engines

struct EngineKind {
  std::string name;
  std::function<std::unique_ptr<Runner>(const Robot&)> make;
};

/// The engines timed, the first being the reference of every ratio. A third engine goes here.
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

// ---------------------------------------------------------------------------------------------
// The check: the engines compute the same thing

double maxAbs(const Eigen::MatrixXd& a) { return a.size() == 0 ? 0.0 : a.cwiseAbs().maxCoeff(); }

struct Difference {
  std::string what;
  double error = 0.0;  ///< max |a - b| / scale
};

/// Compares `other` with `reference` at the configurations and velocities of `robot`. Returns
/// false, after saying why, when they differ by more than `tol`.
bool agree(const Robot& robot, const std::string& name, Runner& reference, Runner& other,
           double tol) {
  std::vector<Difference> worst = {
      {"op-point poses"}, {"op-point Jacobians"}, {"CoM"}, {"CoM Jacobian"}, {"M"}, {"b"}};
  constexpr int kChecked = 16;
  for (int i = 0; i < kChecked; ++i) {
    const Eigen::VectorXd& q = robot.q[static_cast<std::size_t>(i)];
    const Eigen::VectorXd& v = robot.v[static_cast<std::size_t>(i)];
    reference.run(Part::Update, q, v);
    other.run(Part::Update, q, v);
    const Outputs& a = reference.out();
    const Outputs& b = other.out();
    auto note = [&](std::size_t k, double err) { worst[k].error = std::max(worst[k].error, err); };
    for (std::size_t k = 0; k < 4; ++k) {
      note(0, maxAbs(a.pose[k].matrix() - b.pose[k].matrix()));
      note(1, maxAbs(a.J[k] - b.J[k]));
    }
    note(2, (a.com - b.com).cwiseAbs().maxCoeff());
    note(3, maxAbs(a.Jcom - b.Jcom));
    note(4, maxAbs(a.M - b.M) / std::max(1.0, maxAbs(a.M)));
    note(5, maxAbs(a.nle - b.nle) / std::max(1.0, maxAbs(a.nle)));
  }
  bool ok = true;
  std::printf("check %s: %s against native, %d configurations:", robot.label.c_str(), name.c_str(),
              kChecked);
  for (const Difference& d : worst) {
    std::printf(" %s %.1e%s", d.what.c_str(), d.error, d.error > tol ? " (TOO LARGE)" : "");
    ok = ok && d.error <= tol;
  }
  std::printf("\n");
  std::fflush(stdout);
  if (!ok) {
    std::fprintf(stderr,
                 "%s: %s and native disagree beyond %.0e (poses, Jacobians and CoM absolute, M "
                 "and b relative to their largest entry): the timings would not compare the "
                 "same computation\n",
                 robot.label.c_str(), name.c_str(), tol);
  }
  return ok;
}

// ---------------------------------------------------------------------------------------------
// Benchmarks

std::string benchName(const Robot& r, Part p, const std::string& engine) {
  return r.label + "/" + partName(p) + "/" + engine;
}

void benchPart(benchmark::State& state, const Robot* robot, Runner* runner, Part part) {
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % static_cast<std::size_t>(kConfigs);
    runner->run(part, robot->q[k], robot->v[k]);
    benchmark::DoNotOptimize(runner->out().M.data());
    benchmark::DoNotOptimize(runner->out().J[0].data());
    benchmark::ClobberMemory();
  }
}

/// The native functions one at a time, each on transforms already computed for its
/// configuration: where the native time goes.
struct Breakdown {
  const char* name;
  std::function<void(dyn::DynamicsData&, Outputs&, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& v)>
      run;
  bool needsTransforms;  ///< run updateTransforms for the configuration before timing
};

std::vector<Breakdown> breakdowns(const Robot& r) {
  const dyn::RobotModel& m = *r.model;
  const dyn::Frame& f = *r.opPoints[0];
  return {
      {"forwardKinematics",
       [&m](dyn::DynamicsData& d, Outputs&, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
         dyn::forwardKinematics(m, d.kin, q);
       },
       false},
      {"updateTransforms",
       [&m](dyn::DynamicsData& d, Outputs&, const Eigen::VectorXd& q, const Eigen::VectorXd&) {
         dyn::updateTransforms(m, d, q);
       },
       false},
      {"framePose+frameJacobian(local) x1",
       [&m, &f](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd&) {
         o.pose[0] = dyn::framePose(d.kin, f);
         dyn::frameJacobian(m, d.kin, f, o.J[0], true);
       },
       true},
      {"frameJacobian(world) x1",
       [&m, &f](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd&) {
         dyn::frameJacobian(m, d.kin, f, o.J[0], false);
       },
       true},
      {"centerOfMass",
       [&m](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd&) {
         o.com = dyn::centerOfMass(m, d.kin);
       },
       true},
      {"comJacobian",
       [&m](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd&) {
         dyn::comJacobian(m, d.kin, o.Jcom);
       },
       true},
      {"crba",
       [&m](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd&) {
         dyn::crba(m, d, o.M);
       },
       true},
      {"rnea(q,v,0)",
       [&m](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd& v) {
         dyn::rnea(m, d, v, o.zero, o.nle);
       },
       true},
      {"aba",
       [&m](dyn::DynamicsData& d, Outputs& o, const Eigen::VectorXd&, const Eigen::VectorXd& v) {
         dyn::aba(m, d, v, o.zero, o.nle);
       },
       true},
  };
}

void benchBreakdown(benchmark::State& state, const Robot* robot, const Breakdown* b) {
  // One data per configuration, so that timing a function on precomputed transforms does not
  // time the same configuration over and over.
  const dyn::RobotModel& m = *robot->model;
  std::vector<dyn::DynamicsData> data(kConfigs, dyn::DynamicsData(m));
  for (std::size_t k = 0; k < data.size(); ++k) dyn::updateTransforms(m, data[k], robot->q[k]);
  Outputs out(m.nv);
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ % static_cast<std::size_t>(kConfigs);
    b->run(data[k], out, robot->q[k], robot->v[k]);
    benchmark::DoNotOptimize(out.M.data());
    benchmark::ClobberMemory();
  }
}

std::string breakdownName(const Robot& r, const Breakdown& b) {
  return r.label + "/native_breakdown/" + b.name;
}

// ---------------------------------------------------------------------------------------------
// The summary

const char* partLabel(Part p) {
  switch (p) {
    case Part::Fk:
      return "fk (all bodies)";
    case Part::FkSolver:
      return "fk, KDL TreeFkSolverPos";
    case Part::OpPoints:
      return "4 op-points + J";
    case Part::Com:
      return "CoM + Jcom";
    case Part::Mass:
      return "mass matrix";
    case Part::Nle:
      return "nle RNEA(q,v,0)";
    case Part::Update:
      return "whole update";
  }
  return "?";
}

void printSummary(const CollectingReporter& rep, const std::vector<Robot>& robots,
                  const std::vector<EngineKind>& kinds,
                  const std::vector<std::vector<Breakdown>>& bds) {
  std::printf(
      "\nCPU time per call (ns, median of repetitions), same run. Ratios are against the native "
      "engine (native = makeNativeEngine, free = the free functions).\n");
  for (std::size_t r = 0; r < robots.size(); ++r) {
    const Robot& robot = robots[r];
    std::printf("\n%s (nv %d, %zu bodies)\n", robot.label.c_str(), robot.model->nv,
                robot.model->bodies.size());
    std::printf("%-24s", "part");
    for (const EngineKind& k : kinds) std::printf(" %11s", (k.name + " ns").c_str());
    for (std::size_t e = 1; e < kinds.size(); ++e) {
      if (kinds[e].name != "free") std::printf(" %13s", (kinds[e].name + "/native").c_str());
    }
    std::printf("\n");
    for (Part p : kParts) {
      std::printf("%-24s", partLabel(p));
      // fk_solver has no native counterpart of its own: the native fk is the reference.
      const double native =
          rep.median(benchName(robot, p == Part::FkSolver ? Part::Fk : p, kinds[0].name));
      std::vector<double> t;
      for (const EngineKind& k : kinds) {
        const Part own = p == Part::FkSolver && k.name != "kdl" ? Part::Fk : p;
        t.push_back(rep.median(benchName(robot, own, k.name)));
        if (p == Part::FkSolver && k.name != "kdl") {
          std::printf(" %11s", "");
        } else if (t.back() < 0) {
          std::printf(" %11s", "-");
        } else {
          std::printf(" %11.0f", t.back());
        }
      }
      for (std::size_t e = 1; e < kinds.size(); ++e) {
        if (kinds[e].name == "free") continue;
        if (t[e] < 0 || native <= 0 || (p == Part::FkSolver && kinds[e].name != "kdl")) {
          std::printf(" %13s", "-");
        } else {
          std::printf(" %12.2fx", t[e] / native);
        }
      }
      std::printf("\n");
    }
    std::printf("native breakdown (each function alone, transforms already computed):\n");
    for (const Breakdown& b : bds[r]) {
      const double t = rep.median(breakdownName(robot, b));
      if (t >= 0) std::printf("  %-36s %9.0f ns\n", b.name, t);
    }
  }
  std::printf(
      "\nKDL: no free flyer (a 3 prismatic + 3 revolute chain stands in, its Euler-angle rates "
      "converted), no CoM or CoM Jacobian (summed from the segments' poses and "
      "TreeJntToJacSolver Jacobians), no mass matrix for a tree (ChainDynParam is chain-only: "
      "nv TreeIdSolver_RNE calls with unit accelerations), no frame-local Jacobian "
      "(Jacobian::changeBase).\n");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  // The physical copy of a URDF, removed on the way out.
  struct Temporary {
    std::filesystem::path path;
    ~Temporary() {
      std::error_code ignored;
      if (!path.empty()) std::filesystem::remove(path, ignored);
    }
  } temporary;
  std::vector<Robot> robots;
  {
    dyn::ModelOptions corpus;  // as the tests load the published models
    corpus.floatingBase = true;
    corpus.regularise = 1e-6;
    corpus.triangleTolerance = 10.0;
    std::filesystem::path talos =
        std::filesystem::path(SOT_ROBOTS_CORPUS) / "talos_data/talos_reduced.urdf";
    // Simbody refuses TALOS's gripper-motor inertias (triangle inequality): every engine then
    // runs on the copy of the tests, those inertias made physical (the timings do not change).
    if (std::filesystem::exists(talos)) {
      const auto copy = sot::dynamics::robots::physicalCopy(
          talos.string(), std::filesystem::temp_directory_path().string(),
          "sot_bench_talos_" + std::to_string(::getpid()));
      for (const std::string& link : copy.links) {
        std::printf("talos: inertia of %s made physical for Simbody\n", link.c_str());
      }
      if (copy.path != talos.string()) temporary.path = talos = copy.path;
    }
    if (auto r = loadRobot("talos", talos, corpus)) {
      robots.push_back(std::move(*r));
    }
    dyn::ModelOptions own;  // our own model: no relaxation
    own.floatingBase = true;
    if (auto r = loadRobot(
            "adult_humanoid",
            std::filesystem::path(SOT_SOURCE_DIR) / "robots/adult_humanoid/adult_humanoid.urdf",
            own)) {
      robots.push_back(std::move(*r));
    }
  }
  if (robots.empty()) {
    std::printf("no robot to benchmark (no robots corpus beside the project, no adult humanoid)\n");
    benchmark::Shutdown();
    return 0;
  }

  const std::vector<EngineKind> kinds = engineKinds();
  std::vector<std::vector<std::unique_ptr<Runner>>> runners(robots.size());
  std::vector<std::vector<Breakdown>> bds;
  for (std::size_t r = 0; r < robots.size(); ++r) {
    for (const EngineKind& k : kinds) {
      try {
        runners[r].push_back(k.make(robots[r]));
      } catch (const std::exception& e) {
        // Not timed for this robot; the table says "-".
        std::printf("%s: no %s engine: %s\n", robots[r].label.c_str(), k.name.c_str(), e.what());
        runners[r].push_back(nullptr);
      }
    }
    if (!runners[r][0]) return 1;
    for (std::size_t e = 1; e < kinds.size(); ++e) {
      if (!runners[r][e]) continue;
      if (!agree(robots[r], kinds[e].name, *runners[r][0], *runners[r][e], kTolerance)) {
        return 1;
      }
    }
    bds.push_back(breakdowns(robots[r]));
  }

  for (std::size_t r = 0; r < robots.size(); ++r) {
    for (Part p : kParts) {
      for (std::size_t e = 0; e < kinds.size(); ++e) {
        if (!runners[r][e] || !runners[r][e]->can(p)) continue;
        benchmark::RegisterBenchmark(benchName(robots[r], p, kinds[e].name).c_str(), benchPart,
                                     &robots[r], runners[r][e].get(), p);
      }
    }
    for (const Breakdown& b : bds[r]) {
      benchmark::RegisterBenchmark(breakdownName(robots[r], b).c_str(), benchBreakdown, &robots[r],
                                   &b);
    }
  }
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter, robots, kinds, bds);
  benchmark::Shutdown();
  return 0;
}
