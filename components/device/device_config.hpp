#pragma once

#include <string>

#include <sot/params.hpp>
#include <sot/value.hpp>

namespace sot::device {

enum class ControlType { Velocity, Acceleration };
const char* controlTypeName(ControlType type);
/// "velocity" or "acceleration"; throws sot::Error listing both otherwise.
ControlType controlTypeFromName(const std::string& name);

/// A Device's configuration, validated once: every size agrees with nv.
struct DeviceConfig {
  int nv = 0;
  bool floatingBase = false;
  Vector state;     ///< initial q (nv)
  Vector velocity;  ///< initial v (nv)
  ControlType control = ControlType::Velocity;
  double period = 0.0;  ///< seconds per tick; 0: the tick's own period
};

/// The Device's param schema: dimension, robot, floating_base, state, velocity, control_type,
/// period.
ParamSchema deviceParamSchema();

/// From validated params. nv comes from `dimension`, else from `state`, else from the robot
/// file's posture; the robot file also gives floating_base and the initial state unless the
/// params do. Throws sot::Error naming the param (and file) at fault and the size expected.
DeviceConfig deviceConfigFrom(const Params& params);

/// The params that recreate `config` (without the robot file: its facts are written out).
Params deviceParams(const DeviceConfig& config);

}  // namespace sot::device
