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
// built from the same model (kdl_tree.hpp), its results converted to the conventions of
// docs/conventions.md inside the timed loop, and `simbody` makeSimbodyEngine. Before timing, a
// check requires every engine to agree with the native one on what is timed (op-point poses and
// Jacobians to 1e-9, and the CoM, its Jacobian, M and b); the benchmark aborts otherwise.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <kinematics.hpp>
#include <rigid_body_dynamics.hpp>
#include <simbody_physical_copy.hpp>
#include <string>
#include <vector>

#include "bench_dynamics.hpp"
#include "collecting_reporter.hpp"

using namespace sot::bench;

namespace {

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
    corpus.regularisingMass = 1e-6;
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
