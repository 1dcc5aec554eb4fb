# Plugin 'tasks': Task, TaskUnilateral and GainAdaptive (docs/components/tasks.md).
sot_add_plugin(tasks SOURCES
  feature_stack.cpp
  feature_task.cpp
  task.cpp
  task_unilateral.cpp
  gain_adaptive.cpp
  plugin.cpp)
