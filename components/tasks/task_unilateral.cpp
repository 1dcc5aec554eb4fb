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

void checkSize(const Vector& bound, const char* name, Eigen::Index m) {
  if (bound.size() != 0 && bound.size() != m) {
    throw Error(ErrorCode::InvalidArgument,
                std::string(name) + " has size " + std::to_string(bound.size()) +
                    " but the stacked error has size " + std::to_string(m) +
                    " (an empty bound leaves that side free)");
  }
}

void checkOrder(const Vector& inf, const Vector& sup) {
  if (inf.size() == 0 || sup.size() == 0) return;
  for (Eigen::Index i = 0; i < inf.size(); ++i) {
    if (!isFree(inf[i]) && !isFree(sup[i]) && inf[i] > sup[i]) {
      throw Error(ErrorCode::InvalidArgument, "positionInf[" + std::to_string(i) +
                                                  "] = " + toString(Value(inf[i])) +
                                                  " is above positionSup[" + std::to_string(i) +
                                                  "] = " + toString(Value(sup[i])));
    }
  }
}

}  // namespace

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
  checkSize(inf, "positionInf", e.size());
  checkSize(sup, "positionSup", e.size());
  checkOrder(inf, sup);
  const Vector& bound = lower ? inf : sup;
  const double free =
      lower ? -std::numeric_limits<double>::infinity() : std::numeric_limits<double>::infinity();
  out.resize(e.size());
  for (Eigen::Index i = 0; i < e.size(); ++i) {
    out[i] = bound.size() == 0 || isFree(bound[i]) ? free : gain * (bound[i] - e[i]);
  }
}

}  // namespace sot::tasks
