// What the operators' tests share: a factory with the plugin and the test sources, a bench that
// reads outputs at increasing times, random rotations and poses, error capture.
#pragma once

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>
#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <sot/factory.hpp>
#include <sot/plugin.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/pool.hpp>
#include <string>

SOT_PLUGIN_DECLARE(operators);
SOT_PLUGIN_DECLARE(optest);

namespace sot::test {

/// The operators plugin and the test plugin `optest` (entity `Wave`, test_plugin.cpp).
const Factory& operatorsFactory();

/// Registers both plugins with a loader, for tests that load descriptors.
void addTestPlugins(PluginLoader& plugins);

/// The params as the deployment loader hands them: defaults filled in from the type's schema.
Params withDefaults(const std::string& type, Params params);

/// Entities of one pool, each read at a later time than the previous read, so that a read
/// always sees the inputs set before it.
class OperatorBench {
 public:
  Entity& create(const std::string& type, const std::string& name, const Params& params = {});
  void set(Entity& e, const std::string& signal, const Value& v) { e.signal(signal).setValue(v); }
  Value read(Entity& e, const std::string& signal = "sout") { return e.signal(signal).read(++t_); }

  Pool pool;

 private:
  Time t_ = 0;
};

/// A rotation about a uniformly drawn axis by an angle uniform in [0, pi].
Eigen::Matrix3d randomRotation(std::mt19937& rng);
/// A random rotation and a translation in [-2, 2]^3.
Homogeneous randomPose(std::mt19937& rng);
Eigen::Vector3d randomUnit(std::mt19937& rng);

/// Rz(yaw) Ry(pitch) Rx(roll) as a product of Eigen angle-axis rotations.
Eigen::Matrix3d rpyByAxes(const Eigen::Vector3d& rpy);
/// The textbook rotation matrix of a unit quaternion (w, x, y, z).
Eigen::Matrix3d textbookQuaternion(const Eigen::Vector4d& q);

/// The message of the sot::Error that f throws; fails the test when it throws none.
template <class F>
std::string errorOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  ADD_FAILURE() << "no sot::Error thrown";
  return "";
}

}  // namespace sot::test
