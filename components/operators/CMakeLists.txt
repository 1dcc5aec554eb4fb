# Plugin 'operators': selections, stacks, sums and products, pose conversions, the joint
# limitator, the integrator and the derivator (docs/components/operators.md).
sot_add_plugin(operators SOURCES
  arithmetic_ops.cpp
  checks.cpp
  integration.cpp
  joint_limitator.cpp
  oscillator.cpp
  plugin.cpp
  pose_ops.cpp
  selection_ops.cpp
  LINK sot_robotics)
