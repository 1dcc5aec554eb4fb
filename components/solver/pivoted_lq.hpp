#pragma once

#include <Eigen/Core>
#include <sot/value.hpp>

namespace sot::solver {

/// A rank-revealing orthogonal decomposition of a matrix M (rows = equations, cols = unknowns):
/// the Householder QR with column pivoting of its transpose, M^T P = Q R, that is P^T M = R^T
/// Q^T, an LQ factorisation of M with row pivoting. With rank r, the first r columns of Q span
/// M's row space and the last cols - r its null space. Q stays as r Householder reflectors
/// (never formed). A tall M (more rows than unknowns) of full column rank is factored directly
/// instead, M P = Q R: it has no null space, and one factorisation then does the work of two.
/// Buffers are sized by reserve(); compute() and the solves allocate nothing.
class PivotedLq {
 public:
  using Index = Eigen::Index;

  /// Sizes every buffer for matrices of up to maxRows x maxCols (allocates).
  void reserve(Index maxRows, Index maxCols);

  /// Where to write M^T (cols x rows) before compute(); rows <= maxRows, cols <= maxCols.
  Eigen::Block<Matrix> input(Index rows, Index cols);
  /// Factorises the input in place. A row of M is dependent when its norm, once orthogonalised
  /// against the rows chosen before it (largest first), is at most `threshold`. Returns the rank.
  Index compute(double threshold);

  Index rank() const { return rank_; }
  Index rows() const { return rows_; }
  Index cols() const { return cols_; }

  /// y = argmin ||M y - b||^2 + mu^2 ||y||^2 over M's row space (the least-norm solution;
  /// dependent rows take part in the least squares). b has `rows` entries, y `cols`.
  void solve(const Eigen::Ref<const Vector>& b, double mu, Eigen::Ref<Vector> y);
  /// A least-squares solution of M^T lambda = g (g has `cols` entries, lambda `rows`); the
  /// dependent rows get 0.
  void solveTransposed(const Eigen::Ref<const Vector>& g, Eigen::Ref<Vector> lambda);
  /// Z <- Z Q for Z with `cols` columns, computed for its last cols - rank() columns only: they
  /// become M's null space in Z's coordinates (the first rank() columns are left stale). With
  /// `identity`, Z is taken to be the identity (and square) without reading it. The reflectors
  /// are applied as one block, Q = I - V T V^T, so that the work is matrix products.
  void nullSpaceOnTheRight(Eigen::Ref<Matrix> z, bool identity = false);

 private:
  /// Householder QR with column pivoting of the p x q column-major block at a (leading
  /// dimension ld), in place, stopping at the threshold; returns the rank.
  Index pivotedQr(double* a, Index ld, Index p, Index q, double threshold);
  /// u (rank) = argmin ||S u - c||^2 + mu^2 ||u||^2 for S the first `top` rows of s_ (rank
  /// columns) and c those of c_, by a Householder QR of [S; mu I].
  void solveStacked(Index top, double mu, Eigen::Ref<Vector> u);

  Matrix t_;  ///< M^T, then R above the diagonal and the reflectors below
  Matrix m_;  ///< M in the tall case, factored the same way
  bool tall_ = false;
  Vector tau_;            ///< reflector coefficients
  Eigen::VectorXi perm_;  ///< position k holds row perm_(k) of M (column, when tall)
  Vector norms_;          ///< remaining squared norms of the columns of t
  Vector normsAt_;        ///< the same when last computed exactly
  Matrix v_, tf_;         ///< the reflectors as one block: V (cols x rank) and T (rank x rank)
  Matrix w_, wt_;         ///< Z V and T V^T (the trailing rows of V)
  Matrix s_;              ///< [L; mu I] and its QR
  Vector c_;              ///< permuted right-hand side
  Vector h_;              ///< Q^T g
  Vector work_;           ///< Householder workspace
  Index rows_ = 0, cols_ = 0, rank_ = 0;
};

}  // namespace sot::solver
