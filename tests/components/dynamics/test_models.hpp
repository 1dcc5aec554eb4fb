#pragma once

#include <Eigen/Core>
#include <optional>
#include <robot_model.hpp>
#include <string>
#include <vector>

// The robots every dynamics test runs on: each URDF of the published corpus beside the project
// and each robot we ship, with a fixed and with a floating base. Helpers that move q along v.

namespace sot::dynamics::robots {

struct TestRobot {
  std::string path;  ///< the URDF
  bool floatingBase = false;
  bool shipped = false;  ///< ours: loads with the strict default options
  std::string label;     ///< a test-name suffix: file stem and base kind
};

/// Every test robot; the corpus ones only when the corpus is there.
std::vector<TestRobot> allRobots();
/// For INSTANTIATE_TEST_SUITE_P's name generator.
std::string robotLabel(const TestRobot& robot);

/// The model, with the options its published URDF needs (the corpus breaks the triangle
/// inequality in places and has massless moving links).
RobotModel loadTestRobot(const TestRobot& robot);
/// Whether one of `lines` (a model's or an entity's warnings) contains `text`.
bool anyContains(const std::vector<std::string>& lines, const std::string& text);

/// Joint angles inside the limits, a base anywhere, away from the roll-pitch-yaw singularity.
Eigen::VectorXd randomConfiguration(const RobotModel& m, unsigned& seed);
/// Normal random numbers, one per velocity coordinate.
Eigen::VectorXd randomVelocity(const RobotModel& m, unsigned& seed);
/// q moved along velocity v for one unit of time: the base's twist in its own frame.
Eigen::VectorXd integrate(const RobotModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v);
/// The rotation vector (angle times axis) of r.
Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r);

}  // namespace sot::dynamics::robots
