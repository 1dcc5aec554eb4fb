// The hierarchical solver (components/solver/) on a humanoid-like stack, n = 38 (free flyer and
// 32 joints): levels of 12 rows (two feet, 6D each), 3 (CoM), 6 (a hand), 2 (gaze) and 32
// (posture), random well-conditioned Jacobians and targets from a fixed seed.
//
//   upstream/projectors  the seed's formulas as sot-core runs them: per level a full SVD
//                        (Eigen JacobiSVD, complete U and V) of J_k P_{k-1} (m x 38),
//                        x_k = x_{k-1} + (J_k P_{k-1})^+ (b_k - J_k x_{k-1}),
//                        P_k = P_{k-1} - (J_k P)^+ (J_k P) = P_{k-1} - V_r V_r^T
//   upstream/basis       the same with an explicit null-space basis: the SVD of J_k Z_{k-1}
//                        (m x dim Z), Z_k from its right singular vectors
//   solver/equalities    HierarchicalSolver on the five levels
//   solver/limits        the same below a top level of joint limits (one row per joint), 8 of
//                        the 32 bounds made binding (6 bind at the solution), warm-started from the
//                        previous solve as in a control loop
//   solver/limits_cold   the same, the warm start dropped before every solve
//
// Before timing, the solver must agree with both upstream variants to 1e-9 and keep every
// bound; the executable exits 1 otherwise. The summary prints the ratios of one run.
#include <benchmark/benchmark.h>

#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <hierarchical_solver.hpp>
#include <random>
#include <vector>

#include "collecting_reporter.hpp"

namespace {

using sot::Matrix;
using sot::Vector;
using sot::bench::CollectingReporter;
using sot::solver::HierarchicalSolver;
using sot::solver::kInfinity;
using sot::solver::Level;

constexpr Eigen::Index kDofs = 38;
constexpr Eigen::Index kFreeFlyer = 6;
constexpr double kThreshold = 1e-9;

struct Stack {
  std::vector<Matrix> J;
  std::vector<Vector> b;
  Matrix limitRows = Matrix::Identity(kDofs, kDofs);
  Vector lower = Vector::Constant(kDofs, -kInfinity);
  Vector upper = Vector::Constant(kDofs, kInfinity);
  std::vector<Level> equalities, limited;
};

/// Random Jacobians and targets; the levels refer to them, so the stack is built in place.
void fillStack(Stack& s) {
  std::mt19937 rng(38);
  std::normal_distribution<double> g(0.0, 1.0);
  for (Eigen::Index m : {12, 3, 6, 2, 32}) {
    Matrix j(m, kDofs);
    Vector b(m);
    for (Eigen::Index i = 0; i < j.size(); ++i) j.data()[i] = g(rng);
    for (Eigen::Index i = 0; i < m; ++i) b(i) = g(rng);
    s.J.push_back(j);
    s.b.push_back(b);
  }
  for (std::size_t k = 0; k < s.J.size(); ++k)
    s.equalities.push_back(Level::equality(s.J[k], s.b[k]));
}

/// The seed's cascade with explicit projectors as sot-core computes it: per level the full SVD
/// of J_k P_{k-1} (U and V complete, as its dampedInverse does), then P_k = P_{k-1} - V_r V_r^T.
Vector upstreamProjectors(const Stack& s) {
  Vector x = Vector::Zero(kDofs);
  Matrix p = Matrix::Identity(kDofs, kDofs);
  for (std::size_t k = 0; k < s.J.size(); ++k) {
    const Matrix jp = s.J[k] * p;
    Eigen::JacobiSVD<Matrix> svd(jp, Eigen::ComputeFullU | Eigen::ComputeFullV);
    const Eigen::Index r = (svd.singularValues().array() > kThreshold).count();
    const auto v = svd.matrixV().leftCols(r);
    const Matrix pinv = v * svd.singularValues().head(r).cwiseInverse().asDiagonal() *
                        svd.matrixU().leftCols(r).transpose();
    x += pinv * (s.b[k] - s.J[k] * x);
    p -= v * v.transpose();
  }
  return x;
}

/// The same cascade in an explicit null-space basis: the SVD of J_k Z_{k-1}, full V.
Vector upstreamBasis(const Stack& s) {
  Vector x = Vector::Zero(kDofs);
  Matrix z = Matrix::Identity(kDofs, kDofs);
  for (std::size_t k = 0; k < s.J.size() && z.cols() > 0; ++k) {
    const Matrix jz = s.J[k] * z;
    Eigen::JacobiSVD<Matrix> svd(jz, Eigen::ComputeThinU | Eigen::ComputeFullV);
    const Eigen::Index r = (svd.singularValues().array() > kThreshold).count();
    const Vector y = svd.matrixV().leftCols(r) *
                     (svd.singularValues().head(r).cwiseInverse().asDiagonal() *
                      (svd.matrixU().leftCols(r).transpose() * (s.b[k] - s.J[k] * x)));
    x += z * y;
    z = Matrix(z * svd.matrixV().rightCols(jz.cols() - r));
  }
  return x;
}

/// Binding bounds on 8 joints (half the unconstrained velocity), loose ones on the others.
void setLimits(Stack& s, const Vector& free) {
  std::mt19937 rng(7);
  std::vector<Eigen::Index> joints;
  for (Eigen::Index j = kFreeFlyer; j < kDofs; ++j) joints.push_back(j);
  std::shuffle(joints.begin(), joints.end(), rng);
  for (Eigen::Index j = kFreeFlyer; j < kDofs; ++j) {
    s.lower(j) = -std::abs(free(j)) - 1.0;
    s.upper(j) = std::abs(free(j)) + 1.0;
  }
  for (int i = 0; i < 8; ++i) {
    const Eigen::Index j = joints[static_cast<std::size_t>(i)];
    (free(j) > 0 ? s.upper(j) : s.lower(j)) = 0.5 * free(j);
  }
}

const Stack& prepared() {
  static const Stack* s = [] {
    static Stack out;
    fillStack(out);
    setLimits(out, upstreamProjectors(out));
    out.limited.push_back(Level::bounds(out.limitRows, out.lower, out.upper));
    for (const Level& l : out.equalities) out.limited.push_back(l);
    return &out;
  }();
  return *s;
}

/// Same answers before any timing: the solver against both upstream variants, and the limits.
bool check() {
  const Stack& s = prepared();
  HierarchicalSolver solver(kDofs);
  const Vector x = solver.solve(s.equalities);
  const double a = (x - upstreamProjectors(s)).norm();
  const double b = (x - upstreamBasis(s)).norm();
  std::printf("solver vs upstream/projectors %.2e, vs upstream/basis %.2e\n", a, b);
  const Vector y = solver.solve(s.limited);
  const double over =
      std::max((y - s.upper).maxCoeff(), (s.lower - y).maxCoeff());  // <= 0 when within
  std::printf("with limits: %lld bounds binding, largest excess %.2e\n",
              static_cast<long long>(solver.reports()[0].active), over);
  return a < 1e-9 && b < 1e-9 && over < 1e-12 && solver.reports()[0].active >= 4;
}

void benchUpstreamProjectors(benchmark::State& state) {
  const Stack& s = prepared();
  for (auto _ : state) benchmark::DoNotOptimize(upstreamProjectors(s));
}

void benchUpstreamBasis(benchmark::State& state) {
  const Stack& s = prepared();
  for (auto _ : state) benchmark::DoNotOptimize(upstreamBasis(s));
}

void benchSolver(benchmark::State& state, bool limits, bool warm) {
  const Stack& s = prepared();
  const std::vector<Level>& levels = limits ? s.limited : s.equalities;
  HierarchicalSolver solver(kDofs);
  solver.solve(levels);
  for (auto _ : state) {
    if (!warm) solver.resetWarmStart();
    benchmark::DoNotOptimize(solver.solve(levels).data());
    benchmark::ClobberMemory();
  }
}

void printSummary(const CollectingReporter& rep) {
  const double ours = rep.median("solver/equalities");
  if (ours <= 0.0) return;
  std::printf("\nOne solve, n = 38, levels 12/3/6/2/32 (CPU time, median of repetitions)\n");
  for (const char* name : {"upstream/projectors", "upstream/basis", "solver/equalities",
                           "solver/limits", "solver/limits_cold"}) {
    const double t = rep.median(name);
    if (t > 0.0) std::printf("  %-22s %9.0f ns\n", name, t);
  }
  std::printf("Ratios (target: upstream >= 10x the solver; limits <= 3x equalities)\n");
  const auto ratio = [&](const char* what, const char* num, const char* den) {
    const double a = rep.median(num);
    const double b = rep.median(den);
    if (a > 0.0 && b > 0.0) std::printf("  %-36s %6.2fx\n", what, a / b);
  };
  ratio("upstream/projectors / solver", "upstream/projectors", "solver/equalities");
  ratio("upstream/basis / solver", "upstream/basis", "solver/equalities");
  ratio("solver limits / equalities", "solver/limits", "solver/equalities");
  ratio("solver limits cold / equalities", "solver/limits_cold", "solver/equalities");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  if (!check()) {
    std::fprintf(stderr, "the solver and the upstream method disagree: not timing\n");
    return 1;
  }
  benchmark::RegisterBenchmark("upstream/projectors", benchUpstreamProjectors);
  benchmark::RegisterBenchmark("upstream/basis", benchUpstreamBasis);
  benchmark::RegisterBenchmark("solver/equalities", benchSolver, false, true);
  benchmark::RegisterBenchmark("solver/limits", benchSolver, true, true);
  benchmark::RegisterBenchmark("solver/limits_cold", benchSolver, true, false);
  CollectingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  printSummary(reporter);
  benchmark::Shutdown();
  return 0;
}
