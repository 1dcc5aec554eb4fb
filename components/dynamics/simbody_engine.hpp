#pragma once

#include <memory>
#include <string>

#include "engine.hpp"

// The Simbody twin of the native engine: the same queries, computed by Simbody's
// SimbodyMatterSubsystem on a multibody system built from the URDF itself (fixed joints kept as
// welds), mapped onto the conventions of docs/conventions.md. It allocates on every query and
// throws on a non-finite q: it is for cross-checks and the world's physics, not for the real-time
// path. No Simbody header here: simbody_engine.cpp is the only translation unit that includes one.

namespace sot::dynamics {

/// The Simbody engine for `model`, built from the URDF at `urdfPath` that `model` was loaded
/// from (with the same floating base; bodies the model regularised get the same mass). Throws
/// sot::Error when the file cannot be read or does not match the model.
std::unique_ptr<Engine> makeSimbodyEngine(std::shared_ptr<const RobotModel> model,
                                          const std::string& urdfPath);

}  // namespace sot::dynamics
