#include "test_models.hpp"

#include <algorithm>
#include <filesystem>
#include <kinematics.hpp>
#include <random>

namespace sot::dynamics::robots {

namespace {

std::vector<std::string> urdfsUnder(const std::filesystem::path& root) {
  std::vector<std::string> out;
  if (!std::filesystem::is_directory(root)) return out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.is_regular_file() && e.path().extension() == ".urdf") out.push_back(e.path().string());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void addBoth(std::vector<TestRobot>& out, const std::string& path, bool shipped) {
  const std::string stem = std::filesystem::path(path).stem().string();
  for (bool floating : {false, true}) {
    std::string label = stem + (floating ? "_floating" : "_fixed");
    std::replace_if(
        label.begin(), label.end(),
        [](char c) { return !std::isalnum(static_cast<unsigned char>(c)); }, '_');
    out.push_back({path, floating, shipped, label});
  }
}

}  // namespace

std::vector<TestRobot> allRobots() {
  std::vector<TestRobot> out;
  for (const auto& p : urdfsUnder(SOT_ROBOTS_CORPUS)) addBoth(out, p, false);
  for (const auto& p : urdfsUnder(SOT_ROBOTS_DIR)) addBoth(out, p, true);
  return out;
}

std::string robotLabel(const TestRobot& robot) { return robot.label; }

RobotModel loadTestRobot(const TestRobot& robot) {
  ModelOptions o;
  o.floatingBase = robot.floatingBase;
  // Published models load with warnings; forward dynamics gives their massless links 1e-6 kg.
  if (!robot.shipped) o.regularisingMass = 1e-6;
  return loadUrdfFile(robot.path, o);
}

bool anyContains(const std::vector<std::string>& lines, const std::string& text) {
  return std::any_of(lines.begin(), lines.end(),
                     [&](const std::string& l) { return l.find(text) != std::string::npos; });
}

Eigen::VectorXd randomConfiguration(const RobotModel& m, unsigned& seed) {
  std::mt19937 rng(seed++);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::VectorXd q(m.nq);
  for (int i = 0; i < m.nq; ++i) {
    const double lo = std::max(m.lowerJl(i), -1.5);
    const double hi = std::min(m.upperJl(i), 1.5);
    q(i) = lo + (hi - lo) * u(rng);
  }
  if (m.floatingBase) q.segment<3>(3) *= 0.6;
  return q;
}

Eigen::VectorXd randomVelocity(const RobotModel& m, unsigned& seed) {
  std::mt19937 rng(seed++);
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::VectorXd v(m.nv);
  for (int i = 0; i < m.nv; ++i) v(i) = n(rng);
  return v;
}

Eigen::VectorXd integrate(const RobotModel& m, const Eigen::VectorXd& q, const Eigen::VectorXd& v) {
  Eigen::VectorXd out = q + v;
  if (!m.floatingBase) return out;
  const Eigen::Matrix3d r = robotics::rpyToRotation(q(3), q(4), q(5));
  out.head<3>() = q.head<3>() + r * v.head<3>();
  const Eigen::Vector3d w = v.segment<3>(3);
  const Eigen::Matrix3d r2 =
      r * (w.norm() > 0 ? Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix()
                        : Eigen::Matrix3d::Identity());
  out(3) = std::atan2(r2(2, 1), r2(2, 2));
  out(4) = -std::asin(r2(2, 0));
  out(5) = std::atan2(r2(1, 0), r2(0, 0));
  return out;
}

Eigen::Vector3d rotationVector(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd a(r);
  return a.angle() * a.axis();
}

}  // namespace sot::dynamics::robots
