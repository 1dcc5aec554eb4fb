#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <hierarchical_solver.hpp>
#include <random>
#include <sot/error.hpp>

#include "reference.hpp"

// Equality hierarchies against the seed's pseudo-inverse cascade, priorities, damping, and
// what the solver does with singular and infeasible levels.

namespace sot::solver::test {
namespace {

struct Hierarchy {
  std::vector<Matrix> J;
  std::vector<Vector> b;
  std::vector<OwnedLevel> levels;
  Index n = 0;
};

/// 3-6 levels on n = 10..40, sizes 1..n/2+2, about one level in three rank-deficient.
Hierarchy randomHierarchy(std::mt19937& rng) {
  Hierarchy h;
  h.n = std::uniform_int_distribution<Index>(10, 40)(rng);
  const int count = std::uniform_int_distribution<int>(3, 6)(rng);
  std::uniform_int_distribution<Index> rows(1, h.n / 2 + 2);
  std::bernoulli_distribution deficient(0.35);
  for (int k = 0; k < count; ++k) {
    const Index m = rows(rng);
    const Index rank =
        deficient(rng) && m > 1 ? std::uniform_int_distribution<Index>(1, m - 1)(rng) : m;
    h.J.push_back(randomMatrix(rng, m, h.n, rank));
    h.b.push_back(randomVector(rng, m));
    h.levels.push_back(equalityLevel(h.J.back(), h.b.back()));
  }
  return h;
}

TEST(HierarchicalSolver, RandomHierarchiesMatchThePseudoInverseCascade) {
  std::mt19937 rng(20140623);
  int deficientLevels = 0;
  int saturated = 0;
  for (int trial = 0; trial < 60; ++trial) {
    const Hierarchy h = randomHierarchy(rng);
    HierarchicalSolver solver(h.n);
    const Vector& x = solver.solve(views(h.levels));
    std::vector<Index> ranks;
    const Vector ref = pseudoInverseCascade(h.J, h.b, nullptr, 0.0, &ranks);
    // 1e-9, relative once the solution is large (nearly singular square levels).
    ASSERT_LT((x - ref).norm(), 1e-9 * std::max(1.0, ref.norm())) << "trial " << trial;
    Index total = 0;
    for (std::size_t k = 0; k < h.J.size(); ++k) {
      const LevelReport& r = solver.reports()[k];
      EXPECT_EQ(r.rank, ranks[k]) << "trial " << trial << " level " << k;
      EXPECT_NEAR(r.residual, (h.J[k] * ref - h.b[k]).norm(), 1e-9);
      EXPECT_EQ(r.feasible, r.residual <= 1e-9);
      EXPECT_EQ(r.iterations, 0);
      deficientLevels += ranks[k] < h.J[k].rows();
      total += ranks[k];
    }
    saturated += total == h.n;
  }
  // The draw covered both kinds of levels and stacks that use every degree of freedom.
  EXPECT_GT(deficientLevels, 30);
  EXPECT_GT(saturated, 5);
}

TEST(HierarchicalSolver, TheLastLevelFollowsATargetInWhatIsLeft) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    Hierarchy h = randomHierarchy(rng);
    h.J.resize(2);
    h.b.resize(2);
    h.levels.resize(2);
    const Vector q0 = randomVector(rng, h.n);
    HierarchicalSolver solver(h.n);
    const Vector& x = solver.solve(views(h.levels), &q0);
    EXPECT_LT((x - pseudoInverseCascade(h.J, h.b, &q0)).norm(), 1e-9) << "trial " << trial;
  }
}

TEST(HierarchicalSolver, LowerLevelsNeverChangeWhatHigherLevelsAchieve) {
  std::mt19937 rng(99);
  for (double mu : {0.0, 1e-2}) {
    for (int trial = 0; trial < 30; ++trial) {
      Hierarchy h = randomHierarchy(rng);
      HierarchicalSolver solver(h.n);
      solver.options().damping = mu;
      const Vector x = solver.solve(views(h.levels));
      const std::size_t from = 1 + static_cast<std::size_t>(trial) % (h.levels.size() - 1);
      for (std::size_t k = from; k < h.levels.size(); ++k) {
        h.levels[k].A += 3.0 * randomMatrix(rng, h.levels[k].A.rows(), h.n, 1);
        h.levels[k].lower = h.levels[k].upper = 10.0 * randomVector(rng, h.levels[k].A.rows());
      }
      const Vector y = solver.solve(views(h.levels));
      for (std::size_t k = 0; k < from; ++k) {
        EXPECT_LT((h.J[k] * (y - x)).norm(), 1e-9) << "mu " << mu << " trial " << trial;
      }
    }
  }
}

TEST(HierarchicalSolver, DampingMatchesTheDampedCascade) {
  std::mt19937 rng(5);
  for (int trial = 0; trial < 20; ++trial) {
    const Hierarchy h = randomHierarchy(rng);
    HierarchicalSolver solver(h.n);
    solver.options().damping = 0.05;
    const Vector& x = solver.solve(views(h.levels));
    EXPECT_LT((x - pseudoInverseCascade(h.J, h.b, nullptr, 0.05)).norm(), 1e-9);
  }
}

TEST(HierarchicalSolver, DampingBoundsTheSolutionNearASingularity) {
  // J = diag(1, eps): the undamped solution grows as 1/eps, the damped one stays below
  // |b| / (2 mu) in each direction, whatever eps.
  const double mu = 1e-2;
  for (double eps : {1e-1, 1e-3, 1e-5, 1e-7}) {
    std::vector<OwnedLevel> levels{
        equalityLevel((Matrix(2, 2) << 1, 0, 0, eps).finished(), Vector::Ones(2))};
    HierarchicalSolver solver(2);
    const Vector undamped = solver.solve(views(levels));
    EXPECT_NEAR(undamped(1), 1.0 / eps, 1e-6 / eps);
    solver.options().damping = mu;
    const Vector& x = solver.solve(views(levels));
    EXPECT_LE(std::abs(x(1)), 1.0 / (2 * mu) + 1e-12) << "eps " << eps;
    EXPECT_NEAR(x(1), eps / (eps * eps + mu * mu), 1e-12);
    EXPECT_NEAR(x(0), 1.0 / (1.0 + mu * mu), 1e-12);
  }
}

TEST(HierarchicalSolver, FarFromSingularitiesDampingChangesTheSolutionByMuSquared) {
  std::mt19937 rng(11);
  std::vector<OwnedLevel> levels;
  for (Index m : {4, 3, 5})
    levels.push_back(equalityLevel(randomMatrix(rng, m, 15, m), randomVector(rng, m)));
  HierarchicalSolver solver(15);
  const Vector x0 = solver.solve(views(levels));
  double previous = 0.0;
  for (double mu : {1e-2, 1e-3, 1e-4}) {
    solver.options().damping = mu;
    const double diff = (solver.solve(views(levels)) - x0).norm();
    EXPECT_LT(diff, 50.0 * mu * mu) << "mu " << mu;
    if (previous > 0.0) {
      EXPECT_NEAR(previous / diff, 100.0, 5.0);  // second order in mu
    }
    previous = diff;
  }
}

TEST(HierarchicalSolver, ConflictingLevelsKeepThePriorityAndReportTheRest) {
  Matrix e0 = Matrix::Zero(1, 3);
  e0(0, 0) = 1.0;
  std::vector<OwnedLevel> levels{equalityLevel(e0, Vector::Constant(1, 1.0)),
                                 equalityLevel(e0, Vector::Constant(1, 2.0))};
  HierarchicalSolver solver(3);
  const Vector& x = solver.solve(views(levels));
  EXPECT_NEAR(x(0), 1.0, 1e-15);
  EXPECT_TRUE(solver.reports()[0].feasible);
  EXPECT_EQ(solver.reports()[1].rank, 0);
  EXPECT_NEAR(solver.reports()[1].residual, 1.0, 1e-15);
  EXPECT_FALSE(solver.reports()[1].feasible);
  // Damped, the first level keeps a residual of order mu^2: still met, the second still not.
  solver.options().damping = 0.01;
  solver.solve(views(levels));
  EXPECT_NEAR(solver.reports()[0].residual, 1.0 - 1.0 / (1.0 + 1e-4), 1e-12);
  EXPECT_TRUE(solver.reports()[0].feasible);
  EXPECT_FALSE(solver.reports()[1].feasible);
}

TEST(HierarchicalSolver, SingularLevelsAreSolvedInTheLeastSquaresSense) {
  // A zero Jacobian, then twice the same row with different targets.
  std::vector<OwnedLevel> levels{
      equalityLevel(Matrix::Zero(2, 3), (Vector(2) << 1, 2).finished()),
      equalityLevel((Matrix(2, 3) << 1, 1, 0, 1, 1, 0).finished(), (Vector(2) << 1, 3).finished())};
  HierarchicalSolver solver(3);
  const Vector& x = solver.solve(views(levels));
  ASSERT_TRUE(x.allFinite());
  EXPECT_EQ(solver.reports()[0].rank, 0);
  EXPECT_NEAR(solver.reports()[0].residual, std::sqrt(5.0), 1e-14);
  EXPECT_EQ(solver.reports()[1].rank, 1);
  EXPECT_NEAR(x(0) + x(1), 2.0, 1e-14);
  EXPECT_NEAR(x(0), x(1), 1e-14);  // least norm
  EXPECT_NEAR(solver.reports()[1].residual, std::sqrt(2.0), 1e-14);
}

TEST(HierarchicalSolver, InfeasibleBoundsAreSolvedInTheLeastSquaresSense) {
  Matrix e0 = Matrix::Zero(2, 2);
  e0(0, 0) = e0(1, 0) = 1.0;
  // x0 >= 1 and x0 <= 0 at one level; then x0 in [2, 1] (inverted) below.
  std::vector<OwnedLevel> levels{
      {e0, (Vector(2) << 1.0, -kInfinity).finished(), (Vector(2) << kInfinity, 0.0).finished()},
      {e0.topRows(1), Vector::Constant(1, 2.0), Vector::Constant(1, 1.0)}};
  HierarchicalSolver solver(2);
  const Vector& x = solver.solve(views(levels));
  EXPECT_NEAR(x(0), 0.5, 1e-12);
  EXPECT_NEAR(solver.reports()[0].residual, std::sqrt(0.5), 1e-12);
  EXPECT_FALSE(solver.reports()[0].feasible);
  EXPECT_EQ(solver.reports()[0].active, 2);
  EXPECT_NEAR(solver.reports()[1].residual, 1.0, 1e-12);  // |0.5 - 1.5|
  // Without the first level the inverted row aims at its midpoint.
  levels.erase(levels.begin());
  EXPECT_NEAR(solver.solve(views(levels))(0), 1.5, 1e-12);
}

TEST(HierarchicalSolver, MaskedColumnsStayZero) {
  std::mt19937 rng(3);
  Hierarchy h = randomHierarchy(rng);
  std::vector<bool> used(static_cast<std::size_t>(h.n), true);
  used[0] = used[5] = false;
  HierarchicalSolver solver(h.n);
  solver.setColumnMask(used);
  const Vector target = Vector::Ones(h.n);
  const Vector& x = solver.solve(views(h.levels), &target);
  EXPECT_EQ(x(0), 0.0);
  EXPECT_EQ(x(5), 0.0);
  // The reference: the same hierarchy without those columns.
  for (Matrix& j : h.J) j.col(0).setZero(), j.col(5).setZero();
  Vector t = target;
  t(0) = t(5) = 0.0;
  EXPECT_LT((x - pseudoInverseCascade(h.J, h.b, &t)).norm(), 1e-9);
}

TEST(HierarchicalSolver, WrongSizesAreRefusedNamingTheLevel) {
  HierarchicalSolver solver(3);
  std::vector<OwnedLevel> levels{equalityLevel(Matrix::Zero(2, 3), Vector::Zero(2)),
                                 equalityLevel(Matrix::Zero(2, 4), Vector::Zero(2))};
  try {
    solver.solve(views(levels));
    FAIL() << "accepted";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "level 1: A has 4 columns, expected 3");
  }
  levels[1] = {Matrix::Zero(2, 3), Vector::Zero(2), Vector::Zero(3)};
  EXPECT_THROW(solver.solve(views(levels)), Error);
  const Vector target = Vector::Zero(2);
  levels.pop_back();
  EXPECT_THROW(solver.solve(views(levels), &target), Error);
  EXPECT_THROW(solver.setColumnMask({true, false}), Error);
}

}  // namespace
}  // namespace sot::solver::test
