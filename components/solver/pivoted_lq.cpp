#include "pivoted_lq.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace sot::solver {

namespace {

// The factorisations work on raw columns: at these sizes (tens of rows) the set-up of generic
// expression kernels costs more than the arithmetic.

double dot(const double* a, const double* b, Eigen::Index n) {
  double s0 = 0.0;
  double s1 = 0.0;
  Eigen::Index i = 0;
  for (; i + 1 < n; i += 2) {
    s0 += a[i] * b[i];
    s1 += a[i + 1] * b[i + 1];
  }
  if (i < n) s0 += a[i] * b[i];
  return s0 + s1;
}

/// x <- H x for H = I - tau [1; e] [1; e]^T, x of n + 1 entries, e of n.
void reflect(double* x, const double* e, Eigen::Index n, double tau) {
  if (tau == 0.0) return;
  const double s = tau * (x[0] + dot(e, x + 1, n));
  x[0] -= s;
  for (Eigen::Index i = 0; i < n; ++i) x[i + 1] -= s * e[i];
}

/// The Householder reflector H = I - tau [1; v] [1; v]^T with H x = beta e_0 (x of n entries):
/// v replaces x[1..n-1], beta x[0]; returns tau (0 when x is already along e_0).
double householder(double* x, Eigen::Index n) {
  const double c0 = x[0];
  const double tail = dot(x + 1, x + 1, n - 1);
  if (tail <= std::numeric_limits<double>::min()) {
    for (Eigen::Index i = 1; i < n; ++i) x[i] = 0.0;
    return 0.0;
  }
  const double beta = c0 >= 0.0 ? -std::sqrt(c0 * c0 + tail) : std::sqrt(c0 * c0 + tail);
  const double scale = 1.0 / (c0 - beta);
  for (Eigen::Index i = 1; i < n; ++i) x[i] *= scale;
  x[0] = beta;
  return (beta - c0) / beta;
}

/// The essential part of reflector k stored below the diagonal of column k.
const double* essential(const Matrix& a, Eigen::Index k) {
  return a.data() + k * a.outerStride() + k + 1;
}

/// Householder QR of the p x q column-major block at a (leading dimension ld), no pivoting,
/// applied to rhs as it goes: for [L; mu I] (full column rank by construction).
void householderQr(double* a, Eigen::Index ld, Eigen::Index p, Eigen::Index q, double* tau,
                   double* rhs) {
  for (Eigen::Index k = 0; k < q; ++k) {
    double* x = a + k * ld + k;
    tau[k] = householder(x, p - k);
    for (Eigen::Index j = k + 1; j < q; ++j) reflect(a + j * ld + k, x + 1, p - k - 1, tau[k]);
    reflect(rhs + k, x + 1, p - k - 1, tau[k]);
  }
}

/// Forward substitution with the transpose of an upper-triangular r x r block: R^T u = c.
template <class R, class C, class U>
void lowerSolve(const R& r, const C& c, U&& u) {
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    double s = c(i);
    for (Eigen::Index j = 0; j < i; ++j) s -= r(j, i) * u(j);
    u(i) = s / r(i, i);
  }
}

/// Back substitution with an upper-triangular block: R u = c (u may alias c).
template <class R, class C, class U>
void upperSolve(const R& r, const C& c, U&& u) {
  for (Eigen::Index i = u.size() - 1; i >= 0; --i) {
    double s = c(i);
    for (Eigen::Index j = i + 1; j < u.size(); ++j) s -= r(i, j) * u(j);
    u(i) = s / r(i, i);
  }
}

/// dst -= a b. Products of small depth run faster coefficient by coefficient than through the
/// blocked kernel, whose packing then costs more than the arithmetic.
template <class D, class A, class B>
void subtractProduct(D&& dst, const A& a, const B& b) {
  if (a.cols() <= 4) {
    dst.noalias() -= a.lazyProduct(b);
  } else {
    dst.noalias() -= a * b;
  }
}

}  // namespace

void PivotedLq::reserve(Index maxRows, Index maxCols) {
  t_.resize(maxCols, maxRows);
  m_.resize(maxRows, maxCols);
  tau_.resize(std::max(maxRows, maxCols) + 1);
  perm_.resize(std::max(maxRows, maxCols) + 1);
  norms_.resize(std::max(maxRows, maxCols) + 1);
  normsAt_.resize(std::max(maxRows, maxCols) + 1);
  const Index maxRank = std::min(maxRows, maxCols) + 1;
  v_.resize(maxCols, maxRank);
  tf_.resize(maxRank, maxRank);
  w_.resize(maxCols, maxRank);
  wt_.resize(maxRank, maxCols);
  s_.resize(maxRows + maxCols, maxCols);
  c_.resize(maxRows + maxCols);
  h_.resize(std::max(maxRows, maxCols));
  work_.resize(maxRows + maxCols + 1);
  rows_ = cols_ = rank_ = 0;
}

Eigen::Block<Matrix> PivotedLq::input(Index rows, Index cols) {
  rows_ = rows;
  cols_ = cols;
  rank_ = 0;
  tall_ = false;
  return t_.topLeftCorner(cols, rows);
}

PivotedLq::Index PivotedLq::pivotedQr(double* a, Index ld, Index p, Index q, double threshold) {
  for (Index j = 0; j < q; ++j) {
    perm_(j) = static_cast<int>(j);
    norms_(j) = normsAt_(j) = dot(a + j * ld, a + j * ld, p);
  }
  const double threshold2 = threshold * threshold;
  const Index steps = std::min(p, q);
  for (Index k = 0; k < steps; ++k) {
    Index best = k;
    for (Index j = k + 1; j < q; ++j) {
      if (norms_(j) > norms_(best)) best = j;
    }
    if (norms_(best) <= threshold2) return k;
    if (best != k) {
      std::swap_ranges(a + k * ld, a + k * ld + p, a + best * ld);
      std::swap(perm_(k), perm_(best));
      std::swap(norms_(k), norms_(best));
      std::swap(normsAt_(k), normsAt_(best));
    }
    double* x = a + k * ld + k;
    tau_(k) = householder(x, p - k);
    for (Index j = k + 1; j < q; ++j) {
      double* y = a + j * ld;
      reflect(y + k, x + 1, p - k - 1, tau_(k));
      // Downdate the norm; recompute it when most of its digits are lost (as LAPACK's xGEQP3
      // does), so that rank decisions near the threshold use exact norms.
      norms_(j) -= y[k] * y[k];
      if (norms_(j) <= 1.5e-8 * normsAt_(j)) {
        norms_(j) = normsAt_(j) = dot(y + k + 1, y + k + 1, p - k - 1);
      }
    }
  }
  return steps;
}

PivotedLq::Index PivotedLq::compute(double threshold) {
  if (rows_ > cols_) {
    // More rows than unknowns: factor M itself (one QR instead of two) when it has full
    // column rank; M^T stays in t_ for the general path otherwise.
    m_.topLeftCorner(rows_, cols_) = t_.topLeftCorner(cols_, rows_).transpose();
    rank_ = pivotedQr(m_.data(), m_.rows(), rows_, cols_, threshold);
    tall_ = rank_ == cols_;
    if (tall_) return rank_;
  }
  rank_ = pivotedQr(t_.data(), t_.rows(), cols_, rows_, threshold);
  return rank_;
}

void PivotedLq::solve(const Eigen::Ref<const Vector>& b, double mu, Eigen::Ref<Vector> y) {
  y.setZero();
  const Index r = rank_;
  if (r == 0) return;
  if (tall_) {
    // M P = Q R: c = Q^T b, then R (P^T y) = c(0:r), damped or not.
    auto c = c_.head(rows_);
    c = b;
    for (Index k = 0; k < r; ++k) reflect(&c(k), essential(m_, k), rows_ - k - 1, tau_(k));
    auto u = h_.head(r);
    if (mu == 0.0) {
      upperSolve(m_, c, u);
    } else {
      auto s = s_.topLeftCorner(r, r);
      s = m_.topLeftCorner(r, r).triangularView<Eigen::Upper>();
      solveStacked(r, mu, u);
    }
    for (Index k = 0; k < r; ++k) y(perm_(k)) = u(k);
    return;
  }
  for (Index k = 0; k < rows_; ++k) c_(k) = b(perm_(k));
  auto u = y.head(r);
  if (mu == 0.0 && r == rows_) {
    lowerSolve(t_, c_, u);  // R11^T u = c
  } else {
    // L(i, j) = R(j, i), the first r rows of R transposed; below R's diagonal t_ holds
    // reflectors, not zeros.
    auto s = s_.topLeftCorner(rows_, r);
    for (Index j = 0; j < r; ++j) {
      for (Index i = 0; i < rows_; ++i) s(i, j) = (i >= r || j <= i) ? t_(j, i) : 0.0;
    }
    solveStacked(rows_, mu, u);
  }
  // y = Q [u; 0] = H_0 ... H_{r-1} [u; 0].
  for (Index k = r - 1; k >= 0; --k) reflect(&y(k), essential(t_, k), cols_ - k - 1, tau_(k));
}

void PivotedLq::solveStacked(Index top, double mu, Eigen::Ref<Vector> u) {
  const Index r = rank_;
  const Index ms = top + (mu > 0.0 ? r : 0);
  auto s = s_.topLeftCorner(ms, r);
  auto c = c_.head(ms);
  if (mu > 0.0) {
    s.bottomRows(r).setZero();
    s.bottomRows(r).diagonal().setConstant(mu);
    c.tail(r).setZero();
  }
  householderQr(s.data(), s_.rows(), ms, r, work_.data(), c.data());
  upperSolve(s, c, u);
}

void PivotedLq::solveTransposed(const Eigen::Ref<const Vector>& g, Eigen::Ref<Vector> lambda) {
  lambda.setZero();
  const Index r = rank_;
  if (r == 0) return;
  if (tall_) {
    // M^T = P R^T Q^T: R^T w = P^T g, lambda = Q [w; 0] (the least-norm solution).
    auto w = h_.head(r);
    for (Index k = 0; k < r; ++k) c_(k) = g(perm_(k));
    lowerSolve(m_, c_, w);
    lambda.head(r) = w;
    for (Index k = r - 1; k >= 0; --k) {
      reflect(&lambda(k), essential(m_, k), rows_ - k - 1, tau_(k));
    }
    return;
  }
  auto h = h_.head(cols_);
  h = g;
  for (Index k = 0; k < r; ++k) reflect(&h(k), essential(t_, k), cols_ - k - 1, tau_(k));
  // R11 v = (Q^T g)(0:r); lambda(perm(k)) = v(k), 0 for the dependent rows.
  auto v = h.head(r);
  upperSolve(t_, h, v);
  for (Index k = 0; k < r; ++k) lambda(perm_(k)) = v(k);
}

void PivotedLq::nullSpaceOnTheRight(Eigen::Ref<Matrix> z, bool identity) {
  const Index r = rank_;
  const Index d = cols_;
  if (r == 0 || r == d) return;  // nothing changes, or nothing is left
  // Q = H_0 ... H_{r-1} = I - V T V^T (LAPACK's xLARFT, forward, column-wise).
  auto v = v_.topLeftCorner(d, r);
  auto tf = tf_.topLeftCorner(r, r);
  v.setZero();
  tf.setZero();
  for (Index k = 0; k < r; ++k) {
    v(k, k) = 1.0;
    v.col(k).tail(d - k - 1) = t_.col(k).segment(k + 1, d - k - 1);
    tf(k, k) = tau_(k);
    // T(0:k, k) = -tau_k T(0:k, 0:k) V(:, 0:k)^T v_k, with v_k zero above row k.
    auto tmp = work_.head(k);
    for (Index i = 0; i < k; ++i) tmp(i) = v.col(i).tail(d - k).dot(v.col(k).tail(d - k));
    for (Index i = 0; i < k; ++i) {
      tf(i, k) = -tau_(k) * tf.row(i).segment(i, k - i).dot(tmp.segment(i, k - i).transpose());
    }
  }
  // (Z Q)(:, r:) = Z(:, r:) - (Z V) X with X = T V(r:, :)^T (r x (d - r)).
  auto x = wt_.topLeftCorner(r, d - r);
  x.noalias() = tf * v.bottomRows(d - r).transpose();
  auto tail = z.rightCols(d - r);
  if (identity) {
    tail.setZero();
    tail.bottomRows(d - r).diagonal().setOnes();
    subtractProduct(tail, v, x);
  } else {
    auto w = w_.topLeftCorner(z.rows(), r);
    w.noalias() = z * v;
    subtractProduct(tail, w, x);
  }
}

}  // namespace sot::solver
