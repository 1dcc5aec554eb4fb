#include "hierarchical_solver.hpp"

#include <algorithm>
#include <cmath>
#include <sot/error.hpp>
#include <string>

namespace sot::solver {

namespace {

constexpr double kActiveTolerance = 1e-9;  ///< a bound this close counts as reached

[[noreturn]] void badSize(std::size_t k, const std::string& what) {
  throw Error(ErrorCode::InvalidArgument, "level " + std::to_string(k) + ": " + what);
}

}  // namespace

HierarchicalSolver::HierarchicalSolver(Index n) { setDimension(n); }

void HierarchicalSolver::setDimension(Index n) {
  if (n < 0) throw Error(ErrorCode::InvalidArgument, "solver dimension must be >= 0");
  n_ = n;
  mask_.clear();
  structure_.clear();
  x_ = Vector::Zero(n);
}

void HierarchicalSolver::setColumnMask(const std::vector<bool>& used) {
  if (!used.empty() && static_cast<Index>(used.size()) != n_) {
    throw Error(ErrorCode::InvalidArgument, "column mask has " + std::to_string(used.size()) +
                                                " entries, expected " + std::to_string(n_));
  }
  mask_ = used;
  if (std::all_of(mask_.begin(), mask_.end(), [](bool b) { return b; })) mask_.clear();
}

void HierarchicalSolver::resetWarmStart() {
  for (LevelState& s : states_) {
    std::fill(s.warm.begin(), s.warm.end(), 0);
    s.warmHard.clear();
  }
  finalWarm_.clear();
}

void HierarchicalSolver::check(const std::vector<Level>& levels, const Vector* target) const {
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const Level& l = levels[k];
    if (l.A == nullptr || l.lower == nullptr || l.upper == nullptr) badSize(k, "missing matrix");
    if (l.A->cols() != n_) {
      badSize(k,
              "A has " + std::to_string(l.A->cols()) + " columns, expected " + std::to_string(n_));
    }
    if (l.lower->size() != l.A->rows() || l.upper->size() != l.A->rows()) {
      badSize(k, "A has " + std::to_string(l.A->rows()) + " rows but the bounds have sizes " +
                     std::to_string(l.lower->size()) + " and " + std::to_string(l.upper->size()));
    }
  }
  if (target != nullptr && target->size() != n_) {
    throw Error(ErrorCode::InvalidArgument, "target has size " + std::to_string(target->size()) +
                                                ", expected " + std::to_string(n_));
  }
}

void HierarchicalSolver::prepare(const std::vector<Level>& levels) {
  bool same = structure_.size() == levels.size() + 1 && structure_.back() == n_;
  for (std::size_t k = 0; same && k < levels.size(); ++k)
    same = structure_[k] == levels[k].A->rows();
  if (same) return;
  structure_.clear();
  Index total = 0;
  Index widest = 0;
  for (const Level& l : levels) {
    structure_.push_back(l.A->rows());
    total += l.A->rows();
    widest = std::max(widest, l.A->rows());
  }
  structure_.push_back(n_);
  const Index rows = total + widest + 1;
  states_.assign(levels.size(), LevelState{});
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const auto m = static_cast<std::size_t>(levels[k].A->rows());
    LevelState& s = states_[k];
    s.kind.assign(m, RowKind::Free);
    s.lower.resize(levels[k].A->rows());
    s.upper.resize(levels[k].A->rows());
    s.target.resize(levels[k].A->rows());
    s.side.assign(m, 0);
    s.warm.assign(m, 0);
    s.warmHard.reserve(static_cast<std::size_t>(total));
  }
  reports_.assign(levels.size(), LevelReport{});
  finalWarm_.clear();
  finalWarm_.reserve(static_cast<std::size_t>(total));
  hard_.reserve(static_cast<std::size_t>(total));
  activeHard_.reserve(static_cast<std::size_t>(total));
  objRows_.reserve(static_cast<std::size_t>(rows));
  for (Vector* v : {&x0_, &xp_, &xs_, &dir_, &y_, &g_, &gz_}) v->resize(n_);
  zero_ = Vector::Zero(n_);
  rhs_.resize(rows);
  lambda_.resize(rows);
  targets_.resize(rows);
  gathered_.resize(rows, n_);
  hardA_.resize(total + 1, n_);
  for (Vector* v : {&hardAx_, &hardAd_}) v->resize(total + 1);
  for (Vector* v : {&ownAx_, &ownAd_}) v->resize(widest + 1);
  z_.resize(n_, n_);
  zp_.resize(n_, n_);
  hardLq_.reserve(total + 1, n_);
  objLq_.reserve(rows, n_);
}

void HierarchicalSolver::resetBasis() {
  z_.setZero();
  zOff_ = 0;
  zDim_ = 0;
  for (Index j = 0; j < n_; ++j) {
    if (mask_.empty() || mask_[static_cast<std::size_t>(j)]) z_(j, zDim_++) = 1.0;
  }
  zIdentity_ = mask_.empty();
}

const Vector& HierarchicalSolver::solve(const std::vector<Level>& levels, const Vector* target) {
  check(levels, target);
  prepare(levels);
  x_.setZero();
  resetBasis();
  hard_.clear();
  const Vector& goal = target != nullptr ? *target : zero_;
  const int p = static_cast<int>(levels.size());
  // While every level is solved directly, x stays orthogonal to the basis left (each step lies
  // in the row space it removes): without a target the last projection is then a no-op, and
  // the last level's null space is not needed.
  bool orthogonal = true;
  for (int k = 0; k < p; ++k) {
    const Level& level = levels[static_cast<std::size_t>(k)];
    reports_[static_cast<std::size_t>(k)] = LevelReport{};
    states_[static_cast<std::size_t>(k)].minimised = 0;
    classify(k, level);
    if (states_[static_cast<std::size_t>(k)].inequalities == 0 && hard_.empty()) {
      solveEqualities(k, level, !(orthogonal && target == nullptr && k + 1 == p));
    } else {
      orthogonal = false;
      solveWithInequalities(k, &level, goal);
    }
  }
  if (!hard_.empty()) {
    solveWithInequalities(p, nullptr, goal);
  } else if (target != nullptr || !orthogonal) {
    projectOnTarget(goal);
  }
  report(levels);
  return x_;
}

void HierarchicalSolver::classify(int k, const Level& level) {
  LevelState& s = states_[static_cast<std::size_t>(k)];
  s.equalities = 0;
  s.inequalities = 0;
  for (Index i = 0; i < level.A->rows(); ++i) {
    const double lo = std::isnan((*level.lower)(i)) ? -kInfinity : (*level.lower)(i);
    const double hi = std::isnan((*level.upper)(i)) ? kInfinity : (*level.upper)(i);
    const bool finiteLo = std::isfinite(lo);
    const bool finiteHi = std::isfinite(hi);
    RowKind& kind = s.kind[static_cast<std::size_t>(i)];
    s.lower(i) = lo;
    s.upper(i) = hi;
    if (!finiteLo && !finiteHi) {
      kind = RowKind::Free;
    } else if (lo >= hi) {
      // lo == hi is an equality; lo > hi cannot hold: aim between the two.
      kind = RowKind::Equality;
      s.target(i) = finiteLo && finiteHi ? 0.5 * (lo + hi) : (finiteLo ? lo : hi);
      ++s.equalities;
    } else {
      kind = RowKind::Inequality;
      ++s.inequalities;
    }
  }
}

double HierarchicalSolver::ownBound(int k, const Level&, Index i) const {
  const LevelState& s = states_[static_cast<std::size_t>(k)];
  return s.side[static_cast<std::size_t>(i)] > 0 ? s.upper(i) : s.lower(i);
}

HierarchicalSolver::Index HierarchicalSolver::gatherObjective(int k, const Level* level) {
  objRows_.clear();
  objCount_ = 0;
  objDirect_ = nullptr;
  if (level == nullptr) return 0;
  const LevelState& s = states_[static_cast<std::size_t>(k)];
  for (Index i = 0; i < level->A->rows(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (s.kind[u] == RowKind::Equality) {
      targets_(objCount_++) = s.target(i);
    } else if (s.kind[u] == RowKind::Inequality && s.side[u] != 0) {
      targets_(objCount_++) = ownBound(k, *level, i);
    } else {
      continue;
    }
    objRows_.push_back(i);
  }
  if (objCount_ == level->A->rows()) {
    objDirect_ = level->A;  // every row, in order: no copy
  } else {
    for (Index c = 0; c < objCount_; ++c) {
      gathered_.row(c) = level->A->row(objRows_[static_cast<std::size_t>(c)]);
    }
  }
  return objCount_;
}

void HierarchicalSolver::solveEqualities(int k, const Level& level, bool keepBasis) {
  LevelReport& rep = reports_[static_cast<std::size_t>(k)];
  const Index m = gatherObjective(k, &level);
  if (m == 0 || zDim_ == 0) return;
  const auto rows = objective();
  auto t = objLq_.input(m, zDim_);
  if (zIdentity_) {
    t = rows.transpose();
  } else {
    t.noalias() = basis().transpose() * rows.transpose();
  }
  auto r = rhs_.head(m);
  r = targets_.head(m);
  r.noalias() -= rows * x_;
  rep.rank = objLq_.compute(options_.rankThreshold);
  states_[static_cast<std::size_t>(k)].minimised = m;
  auto y = y_.head(zDim_);
  objLq_.solve(r, options_.damping, y);
  if (zIdentity_) {
    x_ += y;
  } else {
    x_.noalias() += basis() * y;
  }
  if (rep.rank == 0 || !keepBasis) return;
  objLq_.nullSpaceOnTheRight(basis(), zIdentity_);
  zOff_ += rep.rank;
  zDim_ -= rep.rank;
  zIdentity_ = false;
}

void HierarchicalSolver::projectOnTarget(const Vector& target) {
  if (zDim_ == 0) return;
  auto y = y_.head(zDim_);
  dir_ = target - x_;
  y.noalias() = basis().transpose() * dir_;
  x_.noalias() += basis() * y;
}

void HierarchicalSolver::report(const std::vector<Level>& levels) {
  for (std::size_t k = 0; k < levels.size(); ++k) {
    const LevelState& s = states_[k];
    LevelReport& rep = reports_[k];
    auto ax = rhs_.head(levels[k].A->rows());
    ax.noalias() = *levels[k].A * x_;
    double sum = 0.0;
    rep.active = 0;
    for (Index i = 0; i < ax.size(); ++i) {
      const RowKind kind = s.kind[static_cast<std::size_t>(i)];
      if (kind == RowKind::Equality) {
        sum += (ax(i) - s.target(i)) * (ax(i) - s.target(i));
      } else if (kind == RowKind::Inequality) {
        const double over = std::max(ax(i) - s.upper(i), s.lower(i) - ax(i));
        if (over > 0.0) sum += over * over;
        if (over >= -kActiveTolerance) ++rep.active;
      }
    }
    rep.residual = std::sqrt(sum);
    const bool dampedOnly = options_.damping > 0.0 && s.minimised > 0 && rep.rank == s.minimised;
    rep.feasible = rep.residual <= options_.feasibilityTolerance || dampedOnly;
  }
}

}  // namespace sot::solver
