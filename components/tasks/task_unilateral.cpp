#include "task_unilateral.hpp"

#include <cmath>
#include <limits>
#include <sot/error.hpp>

#include "dynamic_dependencies.hpp"

namespace sot::tasks {

namespace {

bool isFree(double bound) {
  return !std::isfinite(bound) || std::abs(bound) >= TaskUnilateral::kFreeBound;
}

}  // namespace

bool TaskUnilateral::checkBounds(const Vector& inf, const Vector& sup, Eigen::Index m) {
  for (const Input<Vector>* in : {&positionInf_, &positionSup_}) {
    const Eigen::Index n = in->value().size();
    if (n != 0 && n != m) {
      reportFault(in, ErrorCode::InvalidArgument,
                  "size %lld but the stacked error has size %lld (an empty bound leaves that "
                  "side free)",
                  static_cast<long long>(n), static_cast<long long>(m));
      return false;
    }
  }
  if (inf.size() == 0 || sup.size() == 0) return true;
  for (Eigen::Index i = 0; i < inf.size(); ++i) {
    if (!isFree(inf[i]) && !isFree(sup[i]) && inf[i] > sup[i]) {
      reportFault(&positionInf_, ErrorCode::InvalidArgument,
                  "positionInf[%lld] = %g is above positionSup[%lld] = %g",
                  static_cast<long long>(i), inf[i], static_cast<long long>(i), sup[i]);
      return false;
    }
  }
  return true;
}

TaskUnilateral::TaskUnilateral(const std::string& name) : FeatureTask(name) {
  TaskUnilateral::rewire();
}

ParamSchema TaskUnilateral::paramSchema() {
  ParamSchema s;
  addFeaturesParam(s);
  return s;
}

void TaskUnilateral::rewire() {
  FeatureTask::rewire();
  setFunction<Vector>(taskMin_, [this](Vector& v, Time t) { computeBound(v, t, true); },
                      {&error_, &positionInf_, &positionSup_, &controlGain_});
  setFunction<Vector>(taskMax_, [this](Vector& v, Time t) { computeBound(v, t, false); },
                      {&error_, &positionInf_, &positionSup_, &controlGain_});
}

void TaskUnilateral::computeBound(Vector& out, Time t, bool lower) {
  const Vector& e = error_(t);
  const Vector& inf = positionInf_(t);
  const Vector& sup = positionSup_(t);
  const double gain = controlGain_(t);
  if (!checkBounds(inf, sup, e.size())) return;
  const Vector& bound = lower ? inf : sup;
  const double free =
      lower ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  out.resize(e.size());
  for (Eigen::Index i = 0; i < e.size(); ++i) {
    out[i] = bound.size() == 0 || isFree(bound[i]) ? free : gain * (bound[i] - e[i]);
  }
}

}  // namespace sot::tasks
