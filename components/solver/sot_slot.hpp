#pragma once

#include <optional>
#include <sot/error.hpp>
#include <string>
#include <vector>

#include "sot_entity.hpp"

namespace sot::solver {

/// A pushed task: the managed inputs that read it, `jacobian:NAME` and either `task:NAME` (an
/// equality level) or `taskMin:NAME` and `taskMax:NAME` (an inequality level).
struct Sot::Slot {
  Slot(Sot& owner, Entity& task)
      : name(task.name()),
        inequality(task.findSignal("taskMin") != nullptr && task.findSignal("taskMax") != nullptr),
        jacobian(&owner, "jacobian:" + name),
        lower(&owner, (inequality ? "taskMin:" : "task:") + name) {
    plug(jacobian, task, "jacobian");
    plug(lower, task, inequality ? "taskMin" : "task");
    if (inequality) {
      upper.emplace(&owner, "taskMax:" + name);
      plug(*upper, task, "taskMax");
    }
  }

  void appendInputs(std::vector<SignalBase*>& deps) {
    deps.push_back(&jacobian);
    deps.push_back(&lower);
    if (upper) deps.push_back(&*upper);
  }

  std::string name;
  bool inequality;
  Input<Matrix> jacobian;
  Input<Vector> lower;                 ///< `task`, or `taskMin`
  std::optional<Input<Vector>> upper;  ///< `taskMax`

 private:
  void plug(SignalBase& input, Entity& task, const char* output) {
    SignalBase* from = task.findSignal(output);
    if (from == nullptr || from->direction() != Direction::Out) {
      throw Error(ErrorCode::NotFound,
                  "cannot push " + name + ": it has no output '" + output +
                      "' (a task has outputs jacobian and task, or jacobian, taskMin and "
                      "taskMax)");
    }
    input.setManaged(true);
    input.plug(*from);
  }
};

}  // namespace sot::solver
