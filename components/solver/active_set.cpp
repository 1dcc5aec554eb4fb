// A level with inequalities, or below one: a primal active-set method on the level's
// least-squares problem (docs/components/solver.md, "Inequalities").
//
// Unknowns: x in x_{k-1} + range(Z) (Z keeps every higher optimum) and the level's slacks w.
// Objective: 1/2 ||w||^2 (+ damping). Constraints: the level's rows, A_i x - w_i = b_i for an
// equality, lower_i <= A_i x - w_i <= upper_i for an inequality; and the hard rows, inequality
// rows of higher levels that hold there with zero slack, lower <= a x <= upper.
//
// Working set: the level's inequality rows held at a bound (they then enter the least squares
// with that bound as target) and the hard rows held at a bound (equalities of the step). An
// inequality row of the level outside the working set has w_i = 0, so it must hold; adding one
// to the working set is always feasible, since its slack absorbs the difference.

#include <algorithm>
#include <cmath>

#include "hierarchical_solver.hpp"

namespace sot::solver {

namespace {

constexpr double kDirectionTolerance = 1e-12;   ///< a row this little moved does not block
constexpr double kBoundTolerance = 1e-9;        ///< a hard row this close to its bound is on it
constexpr double kMultiplierTolerance = 1e-10;  ///< multipliers above -this are right
constexpr double kStrictTolerance = 1e-9;       ///< multipliers above this hold a bound
constexpr double kViolationTolerance = 1e-9;    ///< slacks above this are violations

}  // namespace

void HierarchicalSolver::solveWithInequalities(int k, const Level* level, const Vector& target) {
  x0_ = x_;
  startWorkingSet(k, level);
  const Index seen = static_cast<Index>(hard_.size()) +
                     (level ? states_[static_cast<std::size_t>(k)].inequalities : 0);
  const int cap =
      options_.maxIterations > 0 ? options_.maxIterations : 10 + 2 * static_cast<int>(seen);
  bool optimal = false;
  int iterations = 0;
  while (iterations < cap) {
    ++iterations;
    factorActiveHard();
    objectiveStep(k, level, target);
    if (lineSearch(k, level)) continue;  // a row joined the working set
    if (!releaseWorst(k, level, target)) {
      optimal = true;
      break;
    }
  }
  if (level != nullptr) {
    LevelReport& rep = reports_[static_cast<std::size_t>(k)];
    rep.iterations = iterations;
    rep.converged = optimal;
    rep.rank = objRank_;
    states_[static_cast<std::size_t>(k)].minimised = objCount_;
  }
  finishLevel(k, level, optimal);
}

void HierarchicalSolver::startWorkingSet(int k, const Level* level) {
  for (HardRow& h : hard_) {
    h.side = 0;
    h.fixed = false;
  }
  const bool last = level == nullptr;
  const std::vector<WarmKey>& warm =
      last ? finalWarm_ : states_[static_cast<std::size_t>(k)].warmHard;
  for (const WarmKey& key : warm) {
    for (HardRow& h : hard_) {
      if (h.levelIndex == key.levelIndex && h.row == key.row) h.side = key.side;
    }
  }
  if (last) return;
  LevelState& s = states_[static_cast<std::size_t>(k)];
  ownProducts(*level, false);
  for (Index i = 0; i < level->A->rows(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    s.side[u] = 0;
    if (s.kind[u] != RowKind::Inequality) continue;
    // A violated row must start in the working set, at the side it violates.
    const double ax = ownAx_(i);
    if (ax > s.upper(i)) {
      s.side[u] = 1;
    } else if (ax < s.lower(i)) {
      s.side[u] = -1;
    } else {
      s.side[u] = s.warm[u];
    }
  }
}

void HierarchicalSolver::factorActiveHard() {
  if (factorWorkingSet()) return;
  // The warm start no longer fits: more rows than directions left, or rows dependent in the
  // basis, so no move puts them all on their bounds, and a least-squares compromise could
  // push one beyond its other bound. Keep only the rows on their bounds at x, where the
  // move is zero.
  releaseHardRowsOffBound();
  factorWorkingSet();
}

void HierarchicalSolver::releaseHardRowsOffBound() {
  const auto hn = static_cast<Index>(hard_.size());
  if (hn > 0) hardAx_.head(hn).noalias() = hardA_.topRows(hn) * x_;
  for (Index i = 0; i < hn; ++i) {
    HardRow& h = hard_[static_cast<std::size_t>(i)];
    if (h.side != 0 && std::abs(hardAx_(i) - bound(h)) > kBoundTolerance) h.side = 0;
  }
}

bool HierarchicalSolver::factorWorkingSet() {
  activeHard_.clear();
  for (std::size_t i = 0; i < hard_.size(); ++i) {
    if (hard_[i].side != 0) activeHard_.push_back(static_cast<int>(i));
  }
  const Index h = static_cast<Index>(activeHard_.size());
  const Index d = zDim_;
  const auto z = basis();
  zp_.leftCols(d) = z;
  zpOff_ = 0;
  zpDim_ = d;
  xp_ = x_;
  auto t = hardLq_.input(h, d);
  if (h == 0) return true;
  for (Index j = 0; j < h; ++j) {
    const int i = activeHard_[static_cast<std::size_t>(j)];
    const HardRow& r = hard_[static_cast<std::size_t>(i)];
    const auto a = hardA_.row(i);
    t.col(j).noalias() = z.transpose() * a.transpose();
    rhs_(j) = bound(r) - a.dot(x_);
  }
  const Index rank = hardLq_.compute(options_.rankThreshold);
  hardLq_.nullSpaceOnTheRight(zp_.leftCols(d), zIdentity_);
  zpOff_ = rank;
  zpDim_ = d - rank;
  // Warm-started rows may not be on their bounds yet: the least-norm move that puts them there.
  if (rhs_.head(h).cwiseAbs().maxCoeff() == 0.0) return true;
  auto y = y_.head(d);
  hardLq_.solve(rhs_.head(h), 0.0, y);
  xp_.noalias() += z * y;
  for (Index j = 0; j < h; ++j) {
    const int i = activeHard_[static_cast<std::size_t>(j)];
    const double off = hardA_.row(i).dot(xp_) - bound(hard_[static_cast<std::size_t>(i)]);
    if (std::abs(off) > kBoundTolerance) return false;
  }
  return true;
}

void HierarchicalSolver::objectiveStep(int k, const Level* level, const Vector& target) {
  const auto zp = zp_.middleCols(zpOff_, zpDim_);
  const double mu = level != nullptr ? options_.damping : 0.0;
  auto y = y_.head(zpDim_);
  if (mu > 0.0 && zpDim_ > 0) {
    // Damping measures the level's whole step from x0: move xp to the start's projection.
    dir_ = xp_ - x0_;
    y.noalias() = zp.transpose() * dir_;
    xp_.noalias() -= zp * y;
  }
  xs_ = xp_;
  objRank_ = 0;
  if (level == nullptr) {
    // The last level, x = target: zp is orthonormal, so its least squares is a projection.
    objRank_ = zpDim_;
    dir_ = target - xp_;
    y.noalias() = zp.transpose() * dir_;
    xs_.noalias() += zp * y;
    return;
  }
  const Index m = gatherObjective(k, level);
  if (m == 0 || zpDim_ == 0) return;
  const auto rows = objective();
  auto t = objLq_.input(m, zpDim_);
  if (zIdentity_ && zpOff_ == 0) {
    t = rows.transpose();
  } else {
    t.noalias() = zp.transpose() * rows.transpose();
  }
  auto r = rhs_.head(m);
  r = targets_.head(m);
  r.noalias() -= rows * xp_;
  objRank_ = objLq_.compute(options_.rankThreshold);
  objLq_.solve(r, mu, y);
  xs_.noalias() += zp * y;
}

bool HierarchicalSolver::lineSearch(int k, const Level* level) {
  dir_ = xs_ - x_;
  double alpha = 1.0;
  int hardPick = -1;
  Index ownPick = -1;
  signed char side = 0;
  // The largest step keeping a row outside the working set within its bounds.
  auto test = [&](double ad, double ax, double lo, double hi) {
    if (std::abs(ad) <= kDirectionTolerance) return false;
    const double limit = ad > 0.0 ? hi : lo;
    if (!std::isfinite(limit)) return false;
    const double step = std::max((limit - ax) / ad, 0.0);
    if (step >= alpha) return false;
    alpha = step;
    side = ad > 0.0 ? 1 : -1;
    return true;
  };
  const auto hn = static_cast<Index>(hard_.size());
  if (hn > 0) {
    hardAd_.head(hn).noalias() = hardA_.topRows(hn) * dir_;
    hardAx_.head(hn).noalias() = hardA_.topRows(hn) * x_;
  }
  for (Index i = 0; i < hn; ++i) {
    const HardRow& h = hard_[static_cast<std::size_t>(i)];
    if (h.side != 0) continue;
    if (test(hardAd_(i), hardAx_(i), h.lower, h.upper)) {
      hardPick = static_cast<int>(i);
      ownPick = -1;
    }
  }
  if (level != nullptr) {
    const LevelState& s = states_[static_cast<std::size_t>(k)];
    ownProducts(*level, true);
    for (Index i = 0; i < level->A->rows(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (s.kind[u] != RowKind::Inequality || s.side[u] != 0) continue;
      if (test(ownAd_(i), ownAx_(i), s.lower(i), s.upper(i))) {
        ownPick = i;
        hardPick = -1;
      }
    }
  }
  if (hardPick < 0 && ownPick < 0) {
    x_ = xs_;
    return false;
  }
  x_ += alpha * dir_;
  if (hardPick >= 0) hard_[static_cast<std::size_t>(hardPick)].side = side;
  if (ownPick >= 0) {
    states_[static_cast<std::size_t>(k)].side[static_cast<std::size_t>(ownPick)] = side;
  }
  // A short step leaves warm-started hard rows off their bounds: they leave the working set.
  releaseHardRowsOffBound();
  return true;
}

bool HierarchicalSolver::releaseWorst(int k, const Level* level, const Vector& target) {
  double worst = -kMultiplierTolerance;
  int hardPick = -1;
  Index ownPick = -1;
  if (level != nullptr) {
    // A level row's multiplier is its slack, signed by its side.
    const LevelState& s = states_[static_cast<std::size_t>(k)];
    ownProducts(*level, false);
    for (Index i = 0; i < level->A->rows(); ++i) {
      const auto u = static_cast<std::size_t>(i);
      if (s.kind[u] != RowKind::Inequality || s.side[u] == 0) continue;
      const double v = s.side[u] * (ownAx_(i) - ownBound(k, *level, i));
      if (v < worst) {
        worst = v;
        ownPick = i;
      }
    }
  }
  const Index h = static_cast<Index>(activeHard_.size());
  if (h > 0) {
    // Hard rows: (A_W Z)^T lambda = -Z^T grad f, the gradient of the level's objective.
    if (level == nullptr) {
      g_ = x_ - target;
    } else {
      const auto rows = objective();
      auto res = rhs_.head(objCount_);
      res = -targets_.head(objCount_);
      res.noalias() += rows * x_;
      g_.noalias() = rows.transpose() * res;
      const double mu = options_.damping;
      if (mu > 0.0) g_ += (mu * mu) * (x_ - x0_);
    }
    auto gz = gz_.head(zDim_);
    gz.noalias() = basis().transpose() * g_;
    gz = -gz;
    hardLq_.solveTransposed(gz, lambda_.head(h));
    for (Index j = 0; j < h; ++j) {
      const HardRow& r = hard_[static_cast<std::size_t>(activeHard_[static_cast<std::size_t>(j)])];
      const double v = r.side * lambda_(j);
      if (v < worst) {
        worst = v;
        hardPick = activeHard_[static_cast<std::size_t>(j)];
        ownPick = -1;
      }
    }
  }
  if (hardPick >= 0) {
    hard_[static_cast<std::size_t>(hardPick)].side = 0;
    return true;
  }
  if (ownPick < 0) return false;
  // Out of the working set the row must hold: inside its bounds it leaves, beyond the other
  // bound it moves there.
  LevelState& s = states_[static_cast<std::size_t>(k)];
  const double ax = ownAx_(ownPick);
  auto& side = s.side[static_cast<std::size_t>(ownPick)];
  side = (ax >= s.lower(ownPick) && ax <= s.upper(ownPick)) ? 0 : static_cast<signed char>(-side);
  return true;
}

bool HierarchicalSolver::ownFixed(int k, const Level& level, Index i) const {
  const LevelState& s = states_[static_cast<std::size_t>(k)];
  const auto u = static_cast<std::size_t>(i);
  if (s.kind[u] == RowKind::Equality) return true;
  if (s.kind[u] != RowKind::Inequality || s.side[u] == 0) return false;
  return std::abs(ownAx_(i) - ownBound(k, level, i)) > kViolationTolerance;
}

void HierarchicalSolver::finishLevel(int k, const Level* level, bool optimal) {
  // What the levels below must keep: the equalities, the violated rows (at their violation) and
  // the hard rows held with a positive multiplier (they cannot leave their bound without
  // raising this level's residual). The rest stays inequalities.
  bool reuse = optimal;
  for (std::size_t j = 0; j < activeHard_.size(); ++j) {
    HardRow& r = hard_[static_cast<std::size_t>(activeHard_[j])];
    r.fixed = optimal && r.side != 0 && r.side * lambda_(static_cast<Index>(j)) > kStrictTolerance;
    reuse = reuse && r.fixed;
  }
  std::vector<WarmKey>& warmHard =
      level == nullptr ? finalWarm_ : states_[static_cast<std::size_t>(k)].warmHard;
  warmHard.clear();
  for (const HardRow& r : hard_) {
    if (r.side != 0) warmHard.push_back({r.levelIndex, r.row, r.side});
  }
  if (level == nullptr) return;
  LevelState& s = states_[static_cast<std::size_t>(k)];
  ownProducts(*level, false);  // ownFixed() reads it
  for (Index i = 0; i < level->A->rows(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    s.warm[u] = s.side[u];
    if (s.kind[u] == RowKind::Inequality && s.side[u] != 0 && !ownFixed(k, *level, i))
      reuse = false;
  }
  if (reuse) {
    // The level's last factorisations span exactly the fixed rows: keep their null space.
    auto zp = zp_.middleCols(zpOff_, zpDim_);
    Index rank = 0;
    if (objCount_ > 0 && zpDim_ > 0) {
      objLq_.nullSpaceOnTheRight(zp, zIdentity_ && zpOff_ == 0);
      rank = objRank_;
    }
    const Index left = zpDim_ - rank;
    zIdentity_ = zIdentity_ && left == zDim_;
    z_.middleCols(zOff_ + zDim_ - left, left) = zp_.middleCols(zpOff_ + rank, left);
    zOff_ += zDim_ - left;
    zDim_ = left;
  } else {
    fixRows(k, *level);
  }
  keepInequalities(k, *level);
}

void HierarchicalSolver::fixRows(int k, const Level& level) {
  Index f = 0;
  for (std::size_t i = 0; i < hard_.size(); ++i) {
    if (hard_[i].fixed) gathered_.row(f++) = hardA_.row(static_cast<Index>(i));
  }
  for (Index i = 0; i < level.A->rows(); ++i) {
    if (ownFixed(k, level, i)) gathered_.row(f++) = level.A->row(i);
  }
  if (f == 0 || zDim_ == 0) return;
  auto t = objLq_.input(f, zDim_);
  if (zIdentity_) {
    t = gathered_.topRows(f).transpose();
  } else {
    t.noalias() = basis().transpose() * gathered_.topRows(f).transpose();
  }
  const Index rank = objLq_.compute(options_.rankThreshold);
  if (rank == 0) return;
  objLq_.nullSpaceOnTheRight(basis(), zIdentity_);
  zOff_ += rank;
  zDim_ -= rank;
  zIdentity_ = false;
}

void HierarchicalSolver::keepInequalities(int k, const Level& level) {
  std::size_t kept = 0;
  for (std::size_t i = 0; i < hard_.size(); ++i) {
    if (hard_[i].fixed) continue;
    if (kept != i) hardA_.row(static_cast<Index>(kept)) = hardA_.row(static_cast<Index>(i));
    hard_[kept++] = hard_[i];
  }
  hard_.resize(kept);
  const LevelState& s = states_[static_cast<std::size_t>(k)];
  for (Index i = 0; i < level.A->rows(); ++i) {
    const auto u = static_cast<std::size_t>(i);
    if (s.kind[u] != RowKind::Inequality || ownFixed(k, level, i)) continue;
    // Satisfied here (to the tolerance): its bounds widened to hold x exactly.
    const double ax = ownAx_(i);
    hardA_.row(static_cast<Index>(hard_.size())) = level.A->row(i);
    hard_.push_back({k, i, std::min(s.lower(i), ax), std::max(s.upper(i), ax), 0, false});
  }
}

void HierarchicalSolver::ownProducts(const Level& level, bool direction) {
  const Index m = level.A->rows();
  ownAx_.head(m).noalias() = *level.A * x_;
  if (direction) ownAd_.head(m).noalias() = *level.A * dir_;
}

}  // namespace sot::solver
