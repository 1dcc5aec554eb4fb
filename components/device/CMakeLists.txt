# Plugin 'device': the kinematic robot Device (docs/components/device.md).
sot_add_plugin(device SOURCES
  device_config.cpp
  device.cpp
  plugin.cpp
  LINK sot_robotics)
