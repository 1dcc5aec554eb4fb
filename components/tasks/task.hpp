#pragma once

#include <string>

#include "feature_task.hpp"

namespace sot::tasks {

/// sot-core's Task (docs/components/*.md; sot-core's names): stacks the errors and Jacobians of its
/// features and asks for their exponential decrease, task = -controlGain * error (-
/// errorTimeDerivative with feed-forward): the equality level J qdot = task of the solver.
class Task : public FeatureTask {
 public:
  static constexpr const char* kDoc =
      "Stacks features (error, jacobian) and outputs task = -controlGain * error, optionally "
      "minus the stacked errordot (feed-forward)";

  explicit Task(const std::string& name);
  static ParamSchema paramSchema();

  /// The stacked features and the feed-forward switch.
  Params currentParams() const override;

  /// Throws when switching feed-forward on while a stacked feature has no errordot.
  void setWithDerivative(bool on);

 protected:
  void configure(const Params& params) override;
  void rewire() override;

 private:
  void computeTask(Vector& task, Time t);

  bool withDerivative_ = false;
  Input<double> controlGain_{this, "controlGain", 1.0};
  Output<Vector> errordot_{this, "errorTimeDerivative"};
  Output<Vector> task_{this, "task"};
  Output<double> errorNorm_{
      this, "errorNorm", [this](double& n, Time t) { n = error_(t).norm(); }, {&error_}};
};

}  // namespace sot::tasks
