#include "feature_task.hpp"

#include "dynamic_dependencies.hpp"

namespace sot::tasks {

namespace {

ValueList toList(const std::vector<std::string>& names) {
  ValueList out;
  for (const auto& n : names) out.emplace_back(n);
  return out;
}

}  // namespace

FeatureTask::FeatureTask(const std::string& name) : Entity(name) {
  FeatureTask::rewire();
  addCommand("add", "Add the feature entity NAME at the end of the stack",
             [this](const std::string& f) { add(f); });
  addCommand("remove", "Remove feature NAME from the stack",
             [this](const std::string& f) { remove(f); });
  addCommand("clear", "Remove every feature", [this] { clear(); });
  addCommand("list", "The stacked features, in order", [this] {
    return toList(stack_.names());
  }).setReadOnly();
  addRole("task");
}

void FeatureTask::addFeaturesParam(ParamSchema& schema) {
  schema.add("features", ParamType::StringList, "Feature entities to stack, in order")
      .byDefault(Value(ValueList{}));
}

void FeatureTask::configure(const Params& params) {
  pending_ = params.getStringList("features");
  resolved_ = false;
}

void FeatureTask::resolve() {
  stack_.clear();
  for (const auto& f : pending_) stack_.add(f);
  resolved_ = true;
  rewire();
}

Params FeatureTask::currentParams() const {
  Params p;
  p.set("features", toList(resolved_ ? stack_.names() : pending_));
  return p;
}

void FeatureTask::add(const std::string& feature) {
  stack_.add(feature);
  resolved_ = true;
  rewire();
}

void FeatureTask::remove(const std::string& feature) {
  stack_.remove(feature);
  rewire();
}

void FeatureTask::clear() {
  stack_.clear();
  resolved_ = true;
  rewire();
}

void FeatureTask::rewire() {
  setFunction<Vector>(
      error_, [this](Vector& e, Time t) { stack_.stackError(e, t); }, stack_.errorInputs());
  setFunction<Matrix>(
      jacobian_, [this](Matrix& j, Time t) { stack_.stackJacobian(j, t); },
      stack_.errorAndJacobianInputs());
}

}  // namespace sot::tasks
