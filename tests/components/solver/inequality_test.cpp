#include <gtest/gtest.h>

#include <cmath>
#include <hierarchical_solver.hpp>
#include <random>

#include "reference.hpp"

// Inequality hierarchies: against a brute-force enumeration of active sets, warm starts, the
// iteration cap, and bounds that are never violated.

namespace sot::solver::test {
namespace {

/// A random row i of a level: an equality, a two-sided or a one-sided inequality.
void randomBounds(std::mt19937& rng, OwnedLevel& l, Index i, int& inequalities) {
  std::uniform_int_distribution<int> kind(0, 3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::uniform_real_distribution<double> width(0.1, 1.0);
  const int k = inequalities >= 6 ? 0 : kind(rng);
  const double c = g(rng);
  const double w = width(rng);
  l.lower(i) = k == 0 ? c : (k == 3 ? -kInfinity : c - w);
  l.upper(i) = k == 0 ? c : (k == 2 ? kInfinity : c + w);
  inequalities += k != 0;
}

/// n <= 4, 2-3 levels of 1-3 rows, at most 6 inequality rows.
std::vector<OwnedLevel> smallProblem(std::mt19937& rng, Index& n) {
  n = std::uniform_int_distribution<Index>(2, 4)(rng);
  const int count = std::uniform_int_distribution<int>(2, 3)(rng);
  std::uniform_int_distribution<Index> rows(1, 3);
  std::vector<OwnedLevel> levels;
  int inequalities = 0;
  for (int k = 0; k < count; ++k) {
    const Index m = rows(rng);
    OwnedLevel l{randomMatrix(rng, m, n, m), Vector(m), Vector(m)};
    for (Index i = 0; i < m; ++i) randomBounds(rng, l, i, inequalities);
    levels.push_back(std::move(l));
  }
  return levels;
}

TEST(HierarchicalSolverInequalities, SmallProblemsMatchTheBruteForceEnumeration) {
  std::mt19937 rng(2014);
  int withActive = 0;
  int withInfeasible = 0;
  for (int trial = 0; trial < 300; ++trial) {
    Index n = 0;
    const std::vector<OwnedLevel> levels = smallProblem(rng, n);
    HierarchicalSolver solver(n);
    const Vector x = solver.solve(views(levels));
    const Vector ref = bruteForce(levels, n);
    ASSERT_LT((x - ref).norm(), 1e-7)
        << "trial " << trial << "\nx   " << x.transpose() << "\nref " << ref.transpose();
    const std::vector<double> cost = lexicographicCost(levels, ref);
    for (std::size_t k = 0; k < levels.size(); ++k) {
      const LevelReport& r = solver.reports()[k];
      EXPECT_NEAR(r.residual, cost[k], 1e-7);
      EXPECT_TRUE(r.converged);
      withActive += r.active > 0;
      withInfeasible += !r.feasible;
    }
    // A second solve, warm-started from the first, finds the same point.
    EXPECT_LT((solver.solve(views(levels)) - ref).norm(), 1e-7) << "warm, trial " << trial;
  }
  EXPECT_GT(withActive, 100);
  EXPECT_GT(withInfeasible, 100);
}

/// A joint-limit box on every unknown above a stack of equality levels, as the SOT builds it.
std::vector<OwnedLevel> boxedStack(std::mt19937& rng, Index n, double half) {
  std::vector<OwnedLevel> levels;
  levels.push_back({Matrix::Identity(n, n), Vector::Constant(n, -half), Vector::Constant(n, half)});
  for (Index m : {Index{3}, n / 3, n / 2}) {
    levels.push_back(equalityLevel(randomMatrix(rng, m, n, m), 2.0 * randomVector(rng, m)));
  }
  return levels;
}

TEST(HierarchicalSolverInequalities, ABoxOnTopIsNeverViolatedAndKeepsPriorities) {
  std::mt19937 rng(42);
  for (int trial = 0; trial < 30; ++trial) {
    const Index n = std::uniform_int_distribution<Index>(6, 30)(rng);
    std::vector<OwnedLevel> levels = boxedStack(rng, n, 0.3);
    HierarchicalSolver solver(n);
    const Vector x = solver.solve(views(levels));
    EXPECT_LE(x.cwiseAbs().maxCoeff(), 0.3 + 1e-12) << "trial " << trial;
    EXPECT_GT(solver.reports()[0].active, 0);
    for (std::size_t k = 1; k < levels.size(); ++k) EXPECT_TRUE(solver.reports()[k].converged);
    // Perturbing the last level changes neither the box nor what the levels above achieve.
    OwnedLevel& last = levels.back();
    last.lower = last.upper = 5.0 * randomVector(rng, last.A.rows());
    const Vector y = solver.solve(views(levels));
    EXPECT_LE(y.cwiseAbs().maxCoeff(), 0.3 + 1e-12);
    for (std::size_t k = 1; k + 1 < levels.size(); ++k) {
      EXPECT_LT((levels[k].A * (y - x)).norm(), 1e-9) << "trial " << trial << " level " << k;
    }
  }
}

TEST(HierarchicalSolverInequalities, WarmStartsGiveTheColdSolutionInFewerIterations) {
  std::mt19937 rng(8);
  const Index n = 20;
  std::vector<OwnedLevel> levels = boxedStack(rng, n, 0.25);
  HierarchicalSolver warm(n);
  int warmIterations = 0;
  int coldIterations = 0;
  const std::vector<Vector> targets{levels[2].lower, levels[3].lower};
  for (int step = 0; step < 50; ++step) {
    // A slowly moving target, as a control loop sees it.
    const double s = std::sin(0.05 * step);
    levels[2].lower = levels[2].upper = targets[0] * (1.0 + 0.2 * s);
    levels[3].lower = levels[3].upper = targets[1] * (1.0 - 0.3 * s);
    HierarchicalSolver cold(n);
    const Vector expected = cold.solve(views(levels));
    const Vector& x = warm.solve(views(levels));
    ASSERT_LT((x - expected).norm(), 1e-9) << "step " << step;
    for (std::size_t k = 0; k < levels.size(); ++k) {
      coldIterations += cold.reports()[k].iterations;
      warmIterations += warm.reports()[k].iterations;
    }
  }
  EXPECT_LT(warmIterations, coldIterations);
  warm.resetWarmStart();
  HierarchicalSolver cold(n);
  EXPECT_LT((warm.solve(views(levels)) - cold.solve(views(levels))).norm(), 1e-12);
}

TEST(HierarchicalSolverInequalities, TheIterationCapStopsWithAFeasibleFiniteAnswer) {
  std::mt19937 rng(17);
  const Index n = 12;
  std::vector<OwnedLevel> levels = boxedStack(rng, n, 0.1);
  HierarchicalSolver solver(n);
  solver.options().maxIterations = 1;
  const Vector& x = solver.solve(views(levels));
  ASSERT_TRUE(x.allFinite());
  EXPECT_LE(x.cwiseAbs().maxCoeff(), 0.1 + 1e-12);
  bool stopped = false;
  for (const LevelReport& r : solver.reports()) stopped = stopped || !r.converged;
  EXPECT_TRUE(stopped);
}

TEST(HierarchicalSolverInequalities, AHardBoundBeatsALowerEquality) {
  // x0 <= 1 first, then x0 = 3 and x1 = 2 at one level.
  Matrix e0 = Matrix::Zero(1, 2);
  e0(0, 0) = 1.0;
  std::vector<OwnedLevel> levels{
      {e0, Vector::Constant(1, -kInfinity), Vector::Ones(1)},
      equalityLevel(Matrix::Identity(2, 2), Vector(Eigen::Vector2d(3, 2)))};
  HierarchicalSolver solver(2);
  const Vector& x = solver.solve(views(levels));
  EXPECT_NEAR(x(0), 1.0, 1e-14);
  EXPECT_NEAR(x(1), 2.0, 1e-14);
  EXPECT_EQ(solver.reports()[0].active, 1);
  EXPECT_TRUE(solver.reports()[0].feasible);
  EXPECT_NEAR(solver.reports()[1].residual, 2.0, 1e-14);
  EXPECT_EQ(solver.reports()[1].rank, 1);
}

TEST(HierarchicalSolverInequalities, AWarmStartThatNoLongerFitsKeepsTheBounds) {
  // |x_i| <= 1; then x0 + x1 + x2 = 0 and a row that is first empty; then x0 = -5, x1 = 5.
  // The first solve ends with x0 and x1 held at their bounds. When the empty row becomes
  // x2 = 0.5, one direction is left for the two warm-started bounds: no move puts both on
  // their bounds, and the least-squares compromise overshoots x0's. The cold solve is the
  // reference, and the brute force checks it.
  Matrix middle = Matrix::Zero(2, 3);
  middle.row(0).setOnes();
  std::vector<OwnedLevel> levels{
      {Matrix::Identity(3, 3), Vector::Constant(3, -1.0), Vector::Constant(3, 1.0)},
      equalityLevel(middle, Vector::Zero(2)),
      equalityLevel(Matrix::Identity(3, 3).topRows(2), Vector(Eigen::Vector2d(-5, 5)))};
  HierarchicalSolver warm(3);
  const Vector first = warm.solve(views(levels));
  EXPECT_LT((first - Vector(Eigen::Vector3d(-1, 1, 0))).norm(), 1e-12);
  levels[1].A(1, 2) = 1.0;
  levels[1].lower(1) = levels[1].upper(1) = 0.5;
  const Vector& x = warm.solve(views(levels));
  EXPECT_LE(x.cwiseAbs().maxCoeff(), 1.0 + 1e-12) << x.transpose();
  HierarchicalSolver cold(3);
  const Vector& expected = cold.solve(views(levels));
  EXPECT_LT((expected - bruteForce(levels, 3)).norm(), 1e-9);
  EXPECT_LT((x - expected).norm(), 1e-9) << x.transpose() << " vs " << expected.transpose();
  for (std::size_t k = 0; k < levels.size(); ++k) {
    EXPECT_NEAR(warm.reports()[k].residual, cold.reports()[k].residual, 1e-9) << "level " << k;
  }
}

TEST(HierarchicalSolverInequalities, WarmStartsAcrossRankChangesKeepTheBoxAndTheColdAnswer) {
  // A control loop's sequence: a box, then levels whose rows fade in and out (rank changes
  // under the warm start) and far targets that push many bounds active.
  std::mt19937 rng(190);
  const Index n = 8;
  const Matrix a1 = randomMatrix(rng, 3, n, 3), a2 = randomMatrix(rng, 3, n, 3);
  const Matrix b1 = randomMatrix(rng, 4, n, 4), b2 = randomMatrix(rng, 4, n, 4);
  const Vector r1 = randomVector(rng, 3), r2 = 20.0 * randomVector(rng, 4);
  std::vector<OwnedLevel> levels{
      {Matrix::Identity(n, n), Vector::Constant(n, -1.0), Vector::Constant(n, 1.0)},
      equalityLevel(a1, r1),
      equalityLevel(b1, r2)};
  HierarchicalSolver warm(n);
  warm.options().damping = 1e-3;
  HierarchicalSolver cold(n);
  cold.options().damping = 1e-3;
  double worstBox = 0.0, worstGap = 0.0;
  for (int step = 0; step < 400; ++step) {
    const double s = std::sin(0.07 * step), c = std::cos(0.05 * step);
    levels[1].A = a1 + 0.5 * s * a2;
    levels[1].A.row(2) *= std::max(0.0, c);  // a row that vanishes for a while
    levels[1].lower = levels[1].upper = r1 * (1.0 + 0.3 * c);
    levels[2].A = b1 + 0.4 * c * b2;
    levels[2].lower = levels[2].upper = r2 * (1.0 + 0.5 * s);
    const Vector& x = warm.solve(views(levels));
    cold.resetWarmStart();
    const Vector& expected = cold.solve(views(levels));
    worstBox = std::max(worstBox, x.cwiseAbs().maxCoeff() - 1.0);
    worstGap = std::max(worstGap, (x - expected).norm());
  }
  EXPECT_LE(worstBox, 1e-9);
  EXPECT_LE(worstGap, 1e-8);
}

TEST(HierarchicalSolverInequalities, NaNSidesAreMissingSides) {
  Matrix a = Matrix::Identity(1, 1);
  std::vector<OwnedLevel> levels{{a, Vector::Constant(1, std::nan("")), Vector::Constant(1, 0.5)},
                                 equalityLevel(a, Vector::Ones(1))};
  HierarchicalSolver solver(1);
  EXPECT_NEAR(solver.solve(views(levels))(0), 0.5, 1e-15);
}

}  // namespace
}  // namespace sot::solver::test
