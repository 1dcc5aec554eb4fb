#include "reference.hpp"

#include <Eigen/SVD>
#include <cmath>

namespace sot::solver::test {

std::vector<Level> views(const std::vector<OwnedLevel>& levels) {
  std::vector<Level> out;
  for (const OwnedLevel& l : levels) out.push_back(l.view());
  return out;
}

Matrix dampedPseudoInverse(const Matrix& a, double mu, double threshold) {
  Matrix out = Matrix::Zero(a.cols(), a.rows());
  if (a.size() == 0) return out;
  Eigen::JacobiSVD<Matrix> svd(a, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const Vector& s = svd.singularValues();
  for (Index i = 0; i < s.size(); ++i) {
    if (s(i) <= threshold) continue;
    out +=
        (s(i) / (s(i) * s(i) + mu * mu)) * svd.matrixV().col(i) * svd.matrixU().col(i).transpose();
  }
  return out;
}

Matrix pseudoInverse(const Matrix& a, double threshold) {
  return dampedPseudoInverse(a, 0.0, threshold);
}

Index svdRank(const Matrix& a, double threshold) {
  if (a.size() == 0) return 0;
  Eigen::JacobiSVD<Matrix> svd(a);
  return (svd.singularValues().array() > threshold).count();
}

Vector pseudoInverseCascade(const std::vector<Matrix>& J, const std::vector<Vector>& b,
                            const Vector* target, double mu, std::vector<Index>* ranks) {
  const Index n = J.empty() ? (target ? target->size() : 0) : J.front().cols();
  Vector x = Vector::Zero(n);
  Matrix P = Matrix::Identity(n, n);
  if (ranks) ranks->clear();
  for (std::size_t k = 0; k < J.size(); ++k) {
    const Matrix JP = J[k] * P;
    const Matrix exact = pseudoInverse(JP);
    x += (mu > 0.0 ? dampedPseudoInverse(JP, mu) : exact) * (b[k] - J[k] * x);
    P -= exact * JP;
    if (ranks) ranks->push_back(svdRank(JP));
  }
  if (target != nullptr) x += P * (*target - x);
  return x;
}

std::vector<double> lexicographicCost(const std::vector<OwnedLevel>& levels, const Vector& x) {
  std::vector<double> cost;
  for (const OwnedLevel& l : levels) {
    double sum = 0.0;
    for (Index i = 0; i < l.A.rows(); ++i) {
      const double ax = l.A.row(i).dot(x);
      const double lo = l.lower(i);
      const double hi = l.upper(i);
      double w = 0.0;
      if (lo > hi) {
        w = ax - 0.5 * (lo + hi);
      } else if (ax > hi) {
        w = ax - hi;
      } else if (ax < lo) {
        w = lo - ax;
      }
      sum += w * w;
    }
    cost.push_back(std::sqrt(sum));
  }
  cost.push_back(x.norm());
  return cost;
}

bool lexicographicallyBelow(const std::vector<double>& a, const std::vector<double>& b,
                            double tolerance) {
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double scale = 1.0 + std::max(std::abs(a[i]), std::abs(b[i]));
    if (std::abs(a[i] - b[i]) > tolerance * scale) return a[i] < b[i];
  }
  return false;
}

namespace {

struct Inequality {
  std::size_t level;
  Index row;
};

/// The equality hierarchy of one combination: state 0 inactive, 1 at lower, 2 at upper.
bool equalityHierarchy(const std::vector<OwnedLevel>& levels, const std::vector<Inequality>& rows,
                       const std::vector<int>& state, std::vector<Matrix>& J,
                       std::vector<Vector>& b) {
  const Index n = levels.front().A.cols();
  J.clear();
  b.clear();
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const OwnedLevel& l = levels[k];
    std::vector<std::pair<Index, double>> eq;
    for (Index i = 0; i < l.A.rows(); ++i) {
      if (l.lower(i) >= l.upper(i)) eq.emplace_back(i, 0.5 * (l.lower(i) + l.upper(i)));
    }
    for (std::size_t r = 0; r < rows.size(); ++r) {
      if (rows[r].level != k || state[r] == 0) continue;
      const double bound = state[r] == 1 ? l.lower(rows[r].row) : l.upper(rows[r].row);
      if (!std::isfinite(bound)) return false;
      eq.emplace_back(rows[r].row, bound);
    }
    if (eq.empty()) continue;
    J.emplace_back(static_cast<Index>(eq.size()), n);
    b.emplace_back(static_cast<Index>(eq.size()));
    for (std::size_t i = 0; i < eq.size(); ++i) {
      J.back().row(static_cast<Index>(i)) = l.A.row(eq[i].first);
      b.back()(static_cast<Index>(i)) = eq[i].second;
    }
  }
  return true;
}

}  // namespace

Vector bruteForce(const std::vector<OwnedLevel>& levels, Index n) {
  std::vector<Inequality> rows;
  for (std::size_t k = 0; k < levels.size(); ++k) {
    for (Index i = 0; i < levels[k].A.rows(); ++i) {
      const double lo = levels[k].lower(i);
      const double hi = levels[k].upper(i);
      if (lo < hi && (std::isfinite(lo) || std::isfinite(hi))) rows.push_back({k, i});
    }
  }
  std::size_t combinations = 1;
  for (std::size_t r = 0; r < rows.size(); ++r) combinations *= 3;
  Vector best = Vector::Zero(n);
  std::vector<double> bestCost;
  std::vector<int> state(rows.size());
  std::vector<Matrix> J;
  std::vector<Vector> b;
  for (std::size_t c = 0; c < combinations; ++c) {
    std::size_t code = c;
    for (int& s : state) {
      s = static_cast<int>(code % 3);
      code /= 3;
    }
    if (!equalityHierarchy(levels, rows, state, J, b)) continue;
    const Vector x = J.empty() ? Vector(Vector::Zero(n)) : pseudoInverseCascade(J, b);
    const std::vector<double> cost = lexicographicCost(levels, x);
    if (bestCost.empty() || lexicographicallyBelow(cost, bestCost)) {
      bestCost = cost;
      best = x;
    }
  }
  return best;
}

Matrix randomMatrix(std::mt19937& rng, Index m, Index n, Index rank) {
  std::normal_distribution<double> g(0.0, 1.0);
  auto gaussian = [&](Index rows, Index cols) {
    Matrix a(rows, cols);
    for (Index i = 0; i < a.size(); ++i) a.data()[i] = g(rng);
    return a;
  };
  if (rank >= m) return gaussian(m, n);
  return gaussian(m, rank) * gaussian(rank, n) / std::sqrt(static_cast<double>(rank));
}

Vector randomVector(std::mt19937& rng, Index m) {
  std::normal_distribution<double> g(0.0, 1.0);
  Vector v(m);
  for (Index i = 0; i < m; ++i) v(i) = g(rng);
  return v;
}

OwnedLevel equalityLevel(Matrix J, Vector b) {
  OwnedLevel l{std::move(J), b, b};
  return l;
}

}  // namespace sot::solver::test
