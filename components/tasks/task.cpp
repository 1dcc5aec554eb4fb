#include "task.hpp"

#include "dynamic_dependencies.hpp"

namespace sot::tasks {

Task::Task(const std::string& name) : FeatureTask(name) {
  Task::rewire();
  addCommand("setWithDerivative", "Feed-forward on or off: task -= errorTimeDerivative",
             [this](bool on) { setWithDerivative(on); });
  addCommand("getWithDerivative", "Whether feed-forward is on", [this] {
    return withDerivative_;
  }).setReadOnly();
  errorNorm_.addRole("error_norm");
}

ParamSchema Task::paramSchema() {
  ParamSchema s;
  addFeaturesParam(s);
  s.add("feedforward", ParamType::Bool, "Subtract the stacked errordot from the task")
      .byDefault(false);
  return s;
}

void Task::configure(const Params& params) {
  FeatureTask::configure(params);
  setWithDerivative(params.getBool("feedforward"));
}

Params Task::currentParams() const {
  Params p = FeatureTask::currentParams();
  p.set("feedforward", withDerivative_);
  return p;
}

void Task::setWithDerivative(bool on) {
  stack_.setNeedErrordot(on);
  withDerivative_ = on;
  rewire();
}

void Task::rewire() {
  FeatureTask::rewire();
  setFunction<Vector>(
      errordot_, [this](Vector& d, Time t) { stack_.stackErrordot(d, t); },
      stack_.errorAndErrordotInputs());
  auto task = [this](Vector& v, Time t) { computeTask(v, t); };
  if (withDerivative_) {
    setFunction<Vector>(task_, task, {&error_, &errordot_, &controlGain_});
  } else {
    setFunction<Vector>(task_, task, {&error_, &controlGain_});
  }
}

void Task::computeTask(Vector& task, Time t) {
  const Vector& e = error_(t);
  const double gain = controlGain_(t);
  if (withDerivative_) {
    task = -gain * e - errordot_(t);
  } else {
    task = -gain * e;
  }
  // The norm goes with the task, so that it streams without being scheduled.
  errorNorm_.write(e.norm(), t);
}

}  // namespace sot::tasks
