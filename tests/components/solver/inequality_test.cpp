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

TEST(HierarchicalSolverInequalities, NaNSidesAreMissingSides) {
  Matrix a = Matrix::Identity(1, 1);
  std::vector<OwnedLevel> levels{{a, Vector::Constant(1, std::nan("")), Vector::Constant(1, 0.5)},
                                 equalityLevel(a, Vector::Ones(1))};
  HierarchicalSolver solver(1);
  EXPECT_NEAR(solver.solve(views(levels))(0), 0.5, 1e-15);
}

}  // namespace
}  // namespace sot::solver::test
