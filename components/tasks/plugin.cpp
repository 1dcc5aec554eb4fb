#include <sot/plugin.hpp>

#include "gain_adaptive.hpp"
#include "task.hpp"
#include "task_unilateral.hpp"

SOT_PLUGIN(tasks) {
  using namespace sot::tasks;
  registry.add<Task>("Task", Task::kDoc, Task::paramSchema());
  registry.add<TaskUnilateral>("TaskUnilateral", TaskUnilateral::kDoc,
                               TaskUnilateral::paramSchema());
  registry.add<GainAdaptive>("GainAdaptive", GainAdaptive::kDoc, GainAdaptive::paramSchema());
}
