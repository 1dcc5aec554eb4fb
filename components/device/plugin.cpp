#include <sot/plugin.hpp>

#include "device.hpp"

SOT_PLUGIN(device) {
  using sot::device::Device;
  registry.add<Device>("Device", Device::kDoc, Device::paramSchema());
}
