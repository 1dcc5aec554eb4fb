#pragma once

#include <string>

#include "feature_task.hpp"

namespace sot::tasks {

/// An inequality level: bounds positionInf <= error <= positionSup on the stacked feature error,
/// enforced at the velocity level as taskMin <= J qdot <= taskMax with
/// taskMin = controlGain * (positionInf - error), taskMax = controlGain * (positionSup - error).
/// A free side (an empty bound vector, or an entry beyond +-kFreeBound or infinite) gives
/// -infinity or +infinity.
class TaskUnilateral : public FeatureTask {
 public:
  static constexpr const char* kDoc =
      "Inequality task: keeps the stacked feature error between positionInf and positionSup, "
      "taskMin/taskMax = controlGain * (bound - error) on J qdot";
  /// Bounds at least this large in magnitude are free (Dynamic's unbounded limits included).
  static constexpr double kFreeBound = 1e300;

  explicit TaskUnilateral(const std::string& name);
  static ParamSchema paramSchema();

 protected:
  void rewire() override;

 private:
  void computeBound(Vector& out, Time t, bool lower);
  /// Sizes and order of the bounds; false after reporting a fault.
  bool checkBounds(const Vector& inf, const Vector& sup, Eigen::Index m);

  Input<Vector> positionInf_{this, "positionInf", Vector()};
  Input<Vector> positionSup_{this, "positionSup", Vector()};
  Input<double> controlGain_{this, "controlGain", 1.0};
  Output<Vector> taskMin_{this, "taskMin"};
  Output<Vector> taskMax_{this, "taskMax"};
};

}  // namespace sot::tasks
