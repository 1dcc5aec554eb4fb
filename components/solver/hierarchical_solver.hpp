#pragma once

#include <limits>
#include <sot/value.hpp>
#include <vector>

#include "pivoted_lq.hpp"

// Hierarchical least squares on x in R^n (docs/components/solver.md): level after level, each
// level's residual is minimised over the solutions that keep every higher level's optimum, then
// ||x - target|| is minimised over what is left (target 0 by default: the least-norm solution).

namespace sot::solver {

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();

/// One priority level, by reference: the solver copies nothing, and the matrices and vectors
/// must live until solve() returns. Row i reads lower(i) <= (A x)(i) <= upper(i): an equality
/// when lower(i) == upper(i), a one-sided inequality with -inf or +inf on the missing side, no
/// constraint with both infinite. A row whose lower bound exceeds its upper bound asks for the
/// impossible: it is solved as the equality at the midpoint.
struct Level {
  const Matrix* A = nullptr;
  const Vector* lower = nullptr;
  const Vector* upper = nullptr;

  /// J x = b.
  static Level equality(const Matrix& J, const Vector& b) { return {&J, &b, &b}; }
  /// lower <= C x <= upper (rows may mix equalities and inequalities).
  static Level bounds(const Matrix& C, const Vector& lower, const Vector& upper) {
    return {&C, &lower, &upper};
  }
};

/// What a level achieved, at the final solution.
struct LevelReport {
  double residual = 0.0;    ///< norm of the equality residuals and of the bound violations
  Eigen::Index rank = 0;    ///< rank of the rows it minimised, in the null space left to it
  Eigen::Index active = 0;  ///< inequality rows at or beyond a bound
  /// residual <= SolverOptions::feasibilityTolerance or, with damping, the rows it minimised
  /// are independent in the null space left to it (undamped, it would meet them exactly: what is
  /// left is the damping's doing).
  bool feasible = true;
  int iterations = 0;     ///< active-set iterations (0 for an equality level solved directly)
  bool converged = true;  ///< false when the iteration cap stopped the active set
};

struct SolverOptions {
  /// mu >= 0: each level's step y in its null-space basis Z solves
  /// min ||J Z y - r||^2 + mu^2 ||y||^2 (the reduced system [J Z; mu I]); the null space left to
  /// the levels below is the exact one, so damping never weakens a priority.
  double damping = 0.0;
  /// A row of a level's reduced system is dependent when its norm, once orthogonalised against
  /// the level's rows already kept, is at most this (absolute, in the rows' own units).
  double rankThreshold = 1e-9;
  /// A level whose residual is at most this is reported feasible.
  double feasibilityTolerance = 1e-9;
  /// Active-set iterations per level; 0 means 10 + 2 x (the inequality rows the level sees).
  int maxIterations = 0;
};

/// Solves a stack of levels. Sized on the first solve of a given structure (dimension, number
/// of levels, rows per level); later solves of the same structure allocate nothing, take no
/// lock and never produce NaN from finite data. Inequalities at any level go through an active
/// set per level (a cascade: see the docs), warm-started from the previous solve.
class HierarchicalSolver {
 public:
  using Index = Eigen::Index;

  explicit HierarchicalSolver(Index n = 0);

  /// The number of unknowns; forgets the column mask and the warm start.
  void setDimension(Index n);
  Index dimension() const { return n_; }
  /// Columns marked false are not used: x stays 0 there. Empty: every column (the default).
  /// Throws sot::Error on a size other than 0 or n.
  void setColumnMask(const std::vector<bool>& used);

  SolverOptions& options() { return options_; }
  const SolverOptions& options() const { return options_; }

  /// Solves the levels in priority order (first = highest), then minimises ||x - *target||
  /// (||x|| without target) over what the levels leave free. Throws sot::Error when a level's
  /// sizes do not match (n columns, as many bounds as rows) or the target is not of size n.
  const Vector& solve(const std::vector<Level>& levels, const Vector* target = nullptr);

  const Vector& solution() const { return x_; }
  /// One per level of the last solve, in priority order.
  const std::vector<LevelReport>& reports() const { return reports_; }
  /// The next solve starts its active sets empty.
  void resetWarmStart();

 private:
  enum class RowKind : signed char { Free, Equality, Inequality };

  using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

  /// An inequality row of a higher level satisfied there: a hard constraint below. Its
  /// coefficients are the same row of hardA_.
  struct HardRow {
    int levelIndex = 0;
    Index row = 0;
    double lower = 0.0;
    double upper = 0.0;
    signed char side = 0;  ///< in the working set: -1 at lower, +1 at upper, 0 not
    bool fixed = false;    ///< strictly active at the current level: an equality below it
  };
  struct WarmKey {
    int levelIndex;
    Index row;
    signed char side;
  };
  struct LevelState {
    std::vector<RowKind> kind;
    Vector lower, upper;            ///< the bounds, a NaN side read as missing
    Vector target;                  ///< equality rows: the value asked for
    std::vector<signed char> side;  ///< inequality rows in the working set (-1, +1) or not (0)
    std::vector<signed char> warm;  ///< `side` at the end of the previous solve
    std::vector<WarmKey> warmHard;  ///< hard rows active here at the end of the previous solve
    Index equalities = 0;
    Index inequalities = 0;
    Index minimised = 0;  ///< rows in the level's least squares at the end of its solve
  };

  // hierarchical_solver.cpp
  void check(const std::vector<Level>& levels, const Vector* target) const;
  void prepare(const std::vector<Level>& levels);
  void resetBasis();
  void classify(int k, const Level& level);
  void solveEqualities(int k, const Level& level, bool keepBasis);
  void projectOnTarget(const Vector& target);
  void report(const std::vector<Level>& levels);
  Matrix::ColsBlockXpr basis() { return z_.middleCols(zOff_, zDim_); }

  // active_set.cpp
  void solveWithInequalities(int k, const Level* level, const Vector& target);
  void startWorkingSet(int k, const Level* level);
  void factorActiveHard();
  /// Factors the working set's hard rows and moves xp_ onto their bounds; false when that
  /// move leaves one off its bound.
  bool factorWorkingSet();
  /// Hard rows of the working set that x leaves off their bound leave it.
  void releaseHardRowsOffBound();
  void objectiveStep(int k, const Level* level, const Vector& target);
  bool lineSearch(int k, const Level* level);
  bool releaseWorst(int k, const Level* level, const Vector& target);
  void finishLevel(int k, const Level* level, bool optimal);
  void fixRows(int k, const Level& level);
  void keepInequalities(int k, const Level& level);
  bool ownFixed(int k, const Level& level, Index i) const;
  Index gatherObjective(int k, const Level* level);
  /// ownAx_ = A x (and ownAd_ = A dir_ with `direction`) for the level's rows.
  void ownProducts(const Level& level, bool direction);
  /// The rows gathered by gatherObjective(): the level's own matrix when it takes every row.
  Eigen::Ref<const Matrix> objective() const {
    if (objDirect_ != nullptr) return *objDirect_;
    return gathered_.topRows(objCount_);
  }
  double bound(const HardRow& h) const { return h.side > 0 ? h.upper : h.lower; }
  double ownBound(int k, const Level& level, Index i) const;

  Index n_ = 0;
  SolverOptions options_;
  std::vector<bool> mask_;
  bool zIdentity_ = true;

  std::vector<Index> structure_;  ///< rows per level of the prepared structure
  std::vector<LevelState> states_;
  std::vector<LevelReport> reports_;
  std::vector<HardRow> hard_;
  RowMatrix hardA_;              ///< row i: the coefficients of hard_[i]
  Vector hardAx_, hardAd_;       ///< hardA_ x and hardA_ dir_
  Vector ownAx_, ownAd_;         ///< the same for the current level's rows
  std::vector<int> activeHard_;  ///< indices into hard_ of the working set
  std::vector<Index> objRows_;   ///< rows of the current level in the objective
  std::vector<WarmKey> finalWarm_;

  Vector x_, x0_, xp_, xs_, dir_, zero_;
  Vector rhs_, y_, g_, gz_, lambda_;
  Matrix z_, zp_;                ///< orthonormal bases: z_ for the levels below, zp_ inside a level
  Matrix gathered_;              ///< rows copied from the levels, one per row
  Vector targets_;               ///< what the gathered rows ask for
  Index zOff_ = 0, zDim_ = 0;    ///< the basis is z_.middleCols(zOff_, zDim_)
  Index zpOff_ = 0, zpDim_ = 0;  ///< inside a level: zp_.middleCols(zpOff_, zpDim_)
  Index objCount_ = 0;           ///< rows gathered for the objective
  const Matrix* objDirect_ = nullptr;
  Index objRank_ = 0;
  PivotedLq hardLq_, objLq_;
};

}  // namespace sot::solver
