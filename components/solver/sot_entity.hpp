#pragma once

#include <memory>
#include <sot/entity.hpp>
#include <string>
#include <vector>

#include "hierarchical_solver.hpp"

namespace sot::solver {

/// sot-core's SOT (docs/components/*.md; sot-core's names): a stack of tasks in priority order
/// solved for the joint velocities, `control` (nv). A task is any entity with outputs `jacobian` (m
/// x nv) and `task` (m: the level J qdot = task) or `taskMin` and `taskMax` (m: the level taskMin
/// <= J qdot <= taskMax). Pushing one creates managed inputs `jacobian:NAME` and `task:NAME` (or
/// `taskMin:NAME`, `taskMax:NAME`) plugged to it. With `state` and the joint limits plugged,
/// position limits over one period and velocity limits form a level above every task; `q0`, when
/// set, is followed in what the tasks leave free (docs/components/solver.md).
class Sot : public Entity {
 public:
  static constexpr const char* kDoc =
      "Hierarchical solver of a stack of tasks (equalities and inequalities) for the joint "
      "velocities, joint limits above every task";

  explicit Sot(const std::string& name);
  ~Sot() override;
  static ParamSchema paramSchema();

  /// The applied params with `stack` as it is now, so that an export reloads the stack.
  Params currentParams() const override;
  /// Pushes the tasks the `stack` param names.
  void resolve() override;
  void validate(ValidationContext& ctx) const override;
  /// Forgets the warm start: the next solve starts its active sets empty.
  void reset() override;

  /// Appends a task below the others. Throws sot::Error naming the task when it is unknown,
  /// already in the stack, or lacks the outputs.
  void push(const std::string& task);
  void remove(const std::string& task);
  /// One place up (higher priority) or down; nothing at the end of the stack.
  void up(const std::string& task);
  void down(const std::string& task);
  void clear();
  /// Task names, highest priority first.
  std::vector<std::string> list() const;
  /// The solver of the last tick (its reports: the joint limits first when enforced).
  const HierarchicalSolver& solver() const { return solver_; }

 protected:
  void configure(const Params& params) override;

 private:
  struct Slot;
  using Stack = std::vector<std::unique_ptr<Slot>>;

  Stack::iterator find(const std::string& task);
  std::size_t indexOf(const std::string& task);
  /// Re-declares control's dependencies (the task inputs) and resets the warm start.
  void stackChanged();
  void computeControl(Vector& u, Time t);
  /// Fills the limits level; `limited` tells whether there is one. False after a fault.
  bool buildLimits(Time t, bool& limited);
  /// An optional input (empty: unused) of size nv without NaN; false after a fault.
  bool optionalFits(const Input<Vector>& in);
  bool checkTask(const Slot& slot, const Matrix& J, const Vector& lower, const Vector& upper);
  /// The report of task i of the last solve, null when there is none.
  const LevelReport* taskReport(std::size_t i) const;
  void fillReports(Vector& out, Time t, double (*field)(const LevelReport&));
  void copyReports(Vector& out, double (*field)(const LevelReport&)) const;
  std::int64_t computeStatus(Time t);
  std::int64_t statusFlags() const;
  std::int64_t limitsActiveNow() const;
  /// Writes the report outputs with every solve, so that they stream with the control (a
  /// subscription computes nothing) at no cost beyond a copy.
  void publishReports(Time t);
  std::string display() const;
  /// Roles and properties for clients: a solver, its stack commands and reports.
  void declareMetadata();

  Eigen::Index nv_ = 0;
  double period_ = 0.005;
  std::vector<bool> selection_;
  std::vector<std::string> pending_;  ///< the `stack` param, pushed by resolve()
  Stack stack_;
  HierarchicalSolver solver_;
  std::vector<Level> levels_;
  bool limited_ = false;  ///< the last solve had the limits level
  Matrix limitRows_;
  Vector limitLower_, limitUpper_;

  Input<double> damping_{this, "damping", 0.0};
  Input<Vector> q0_{this, "q0", Vector()};
  Input<Vector> state_{this, "state", Vector()};
  Input<Vector> lowerJl_{this, "lowerJl", Vector()};
  Input<Vector> upperJl_{this, "upperJl", Vector()};
  Input<Vector> upperVl_{this, "upperVl", Vector()};
  Output<Vector> control_{this, "control"};
  Output<Vector> residuals_;
  Output<Vector> ranks_;
  Output<Vector> active_;
  Output<std::int64_t> status_;
  Output<std::int64_t> limitsActive_;
};

}  // namespace sot::solver
