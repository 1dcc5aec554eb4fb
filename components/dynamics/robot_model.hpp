#pragma once

#include <robotics/robot_model.hpp>

// The dynamics algorithms work on the robotics library's model; these are its names here.

namespace sot::dynamics {

using robotics::Body;
using robotics::BodyIndex;
using robotics::Frame;
using robotics::Inertia;
using robotics::Joint;
using robotics::JointType;
using robotics::jointTypeName;
using robotics::kNone;
using robotics::loadUrdfFile;
using robotics::ModelOptions;
using robotics::parseUrdf;
using robotics::physicalModel;
using robotics::readUrdfFile;
using robotics::RobotModel;

}  // namespace sot::dynamics
