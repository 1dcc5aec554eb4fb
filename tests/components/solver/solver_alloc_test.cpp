#include <gtest/gtest.h>

#include <cmath>
#include <hierarchical_solver.hpp>
#include <random>

#include "../../rt/alloc_counter.hpp"
#include "reference.hpp"

// The solver allocates only on the first solve of a structure.

namespace sot::solver::test {
namespace {

TEST(HierarchicalSolverAllocations, SolvesAfterTheFirstAllocateNothing) {
  if (!sot::test::mallocCounted()) GTEST_SKIP() << "malloc is owned by the sanitizer";
  std::mt19937 rng(4);
  const Index n = 24;
  // A box on every unknown, an inequality level, then equality levels (one rank-deficient).
  std::vector<OwnedLevel> levels;
  levels.push_back({Matrix::Identity(n, n), Vector::Constant(n, -0.3), Vector::Constant(n, 0.3)});
  levels.push_back(
      {randomMatrix(rng, 3, n, 3), Vector::Constant(3, -0.2), Vector::Constant(3, 0.2)});
  for (Index m : {Index{6}, Index{5}, Index{18}}) {
    levels.push_back(equalityLevel(randomMatrix(rng, m, n, m == 5 ? 3 : m), randomVector(rng, m)));
  }
  const std::vector<Vector> base{levels[2].lower, levels[3].lower, levels[4].lower};
  const std::vector<Level> view = views(levels);
  HierarchicalSolver solver(n);
  solver.options().damping = 1e-3;
  std::vector<bool> mask(static_cast<std::size_t>(n), true);
  mask[3] = false;
  solver.setColumnMask(mask);
  const Vector target = Vector::Constant(n, 0.1);
  solver.solve(view, &target);
  Index active = 0;
  int iterations = 0;
  sot::test::AllocWindow window;
  for (int step = 0; step < 300; ++step) {
    // Moving targets, so that the active sets change from solve to solve.
    const double s = std::sin(0.1 * step);
    for (std::size_t k = 0; k < 3; ++k) {
      levels[k + 2].lower = base[k] * (1.0 + 0.8 * s);
      levels[k + 2].upper = levels[k + 2].lower;
    }
    solver.solve(view, &target);
    active += solver.reports()[0].active + solver.reports()[1].active;
    iterations += solver.reports()[2].iterations;
  }
  const sot::test::AllocCount d = window.delta();
  EXPECT_EQ(d.total(), 0u) << d.news << " new, " << d.mallocs << " malloc";
  EXPECT_GT(active, 300) << "bounds were active";
  EXPECT_GT(iterations, 300) << "the active set worked";
  EXPECT_EQ(solver.solution()(3), 0.0);
}

}  // namespace
}  // namespace sot::solver::test
