#pragma once

#include <array>
#include <engine.hpp>
#include <hierarchical_solver.hpp>
#include <memory>
#include <sot/runtime.hpp>
#include <vector>

// The default deployment's tick (deploy/humanoid.json) written by hand, without the graph:
// the same library calls (native engine, pose errors, hierarchical solver, free-flyer
// integration) on buffers sized once, each quantity computed once. Its constants (limits,
// references, gains, the target's circle) are read from a loaded graph, so both start from the
// same data; the benchmark checks that both then follow the same trajectory.

namespace sot::bench {

class DirectHumanoid {
 public:
  /// Reads the constants and the initial state from `graph`, a freshly loaded humanoid.json.
  explicit DirectHumanoid(const Graph& graph);

  /// One tick k: the same computation as the graph's tick at time k.
  void tick(std::int64_t k);
  /// The parts of tick(), for the breakdown: the target, kinematics, tasks and limits at k;
  /// the solve; the device's integration.
  void prepare(std::int64_t k);
  void solve();
  void integrate();
  const Vector& state() const { return q_; }
  const Vector& control() const { return u_; }

 private:
  enum OpPoint { LeftFoot, RightFoot, RightHand, Gaze, kOpPoints };
  struct Task {
    Matrix J;
    Vector task;
  };

  void readConstants(const Graph& graph);
  void sampleTarget(double t);
  void kinematics();
  void tasks();
  void footTask(OpPoint p, const Homogeneous& reference, Task& out);
  void handTask();
  void gazeTask();
  void buildLimits();

  std::shared_ptr<const dynamics::RobotModel> model_;
  std::unique_ptr<dynamics::Engine> engine_;
  std::array<const dynamics::Frame*, kOpPoints> frames_{};
  std::array<Homogeneous, kOpPoints> pose_;
  std::array<Matrix, kOpPoints> jq_;
  Eigen::Vector3d com_;
  Matrix jcom_;

  double period_ = 0.0, damping_ = 0.0;
  double gainFoot_ = 0.0, gainCom_ = 0.0, gainHand_ = 0.0, gainGaze_ = 0.0, gainPosture_ = 0.0;
  Vector amplitude_, phase_, offset_;
  double omega_ = 0.0;
  Vector target_, targetDot_;
  Homogeneous targetPose_, leftRef_, rightRef_;
  Eigen::Vector3d comRef_;
  Vector posture_, lower_, upper_, vmax_;

  Eigen::Matrix<double, 6, 1> handPose_;  ///< (x, y, z, roll, pitch, yaw), as the graph's
  Vector q_, u_, v_;
  std::array<Task, 6> levelsData_;  ///< left foot, right foot, CoM, hand, gaze, posture
  Matrix limitRows_;
  Vector limitLower_, limitUpper_;
  std::vector<solver::Level> levels_;
  solver::HierarchicalSolver solver_;
};

}  // namespace sot::bench
