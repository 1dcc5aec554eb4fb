#include "feature_stack.hpp"

#include <algorithm>
#include <sot/error.hpp>
#include <sot/pool.hpp>
#include <unordered_set>

namespace sot::tasks {

namespace {

/// Whether `feature` has an output `name` of type `type`.
bool hasOutput(const Entity& feature, const char* name, ValueType type) {
  const SignalBase* s = feature.findSignal(name);
  return s != nullptr && s->direction() == Direction::Out && s->type() == type;
}

}  // namespace

void FeatureStack::checkFeature(const Entity& feature) const {
  if (!hasOutput(feature, "error", ValueType::Vector) ||
      !hasOutput(feature, "jacobian", ValueType::Matrix) ||
      (needErrordot_ && !hasOutput(feature, "errordot", ValueType::Vector))) {
    throw Error(ErrorCode::NotFound,
                "entity " + feature.name() + " (" + feature.className() +
                    ") is not a feature: it needs outputs error (vector), jacobian (matrix)" +
                    (needErrordot_ ? " and errordot (vector, the task has feed-forward)" : ""));
  }
}

void FeatureStack::checkNoCycle(const Entity& feature) const {
  // The stacked outputs will read the feature: refuse a feature that reads the owner already.
  std::vector<const SignalBase*> todo;
  for (const char* name : {"error", "jacobian", "errordot"}) {
    if (const SignalBase* s = feature.findSignal(name)) todo.push_back(s);
  }
  std::unordered_set<const SignalBase*> seen;
  while (!todo.empty()) {
    const SignalBase* s = todo.back();
    todo.pop_back();
    if (!seen.insert(s).second) continue;
    if (s->entity() == &owner_) {
      throw Error(ErrorCode::Cycle, "feature " + feature.name() + " depends on " + s->fullName() +
                                        ": stacking it in " + owner_.name() +
                                        " would close a cycle");
    }
    if (s->source() != nullptr) todo.push_back(s->source());
    for (const SignalBase* d : s->dependencies()) todo.push_back(d);
  }
}

FeatureStack::Slot& FeatureStack::slotFor(const std::string& feature, bool withErrordot) {
  auto it = std::find_if(slots_.begin(), slots_.end(),
                         [&](const std::unique_ptr<Slot>& s) { return s->feature == feature; });
  Slot* slot = it != slots_.end() ? it->get() : nullptr;
  if (slot == nullptr) {
    auto fresh = std::make_unique<Slot>();
    fresh->feature = feature;
    fresh->error = std::make_unique<Input<Vector>>(&owner_, "error_" + feature);
    fresh->jacobian = std::make_unique<Input<Matrix>>(&owner_, "jacobian_" + feature);
    fresh->error->setManaged(true);
    fresh->jacobian->setManaged(true);
    slot = fresh.get();
    slots_.push_back(std::move(fresh));
  }
  if (withErrordot && !slot->errordot) {
    slot->errordot = std::make_unique<Input<Vector>>(&owner_, "errordot_" + feature);
    slot->errordot->setManaged(true);
  }
  return *slot;
}

void FeatureStack::plug(Slot& slot, const std::string& feature) {
  Pool& pool = *owner_.pool();
  pool.plug(feature + ".error", slot.error->fullName());
  pool.plug(feature + ".jacobian", slot.jacobian->fullName());
  if (slot.errordot) {
    if (hasOutput(pool.entity(feature), "errordot", ValueType::Vector)) {
      pool.plug(feature + ".errordot", slot.errordot->fullName());
    } else {
      slot.errordot->unplug();
    }
  }
}

void FeatureStack::unplug(Slot& slot) {
  slot.error->unplug();
  slot.jacobian->unplug();
  if (slot.errordot) slot.errordot->unplug();
}

void FeatureStack::add(const std::string& feature) {
  if (owner_.pool() == nullptr) {
    throw Error(ErrorCode::InvalidArgument,
                owner_.name() + " is not in a pool: features are found by name in its pool");
  }
  const Entity* f = owner_.pool()->find(feature);
  if (f == nullptr) {
    throw Error(ErrorCode::NotFound, "no feature entity named '" + feature + "' in the pool");
  }
  for (const Slot* s : active_) {
    if (s->feature == feature) {
      throw Error(ErrorCode::AlreadyExists, "feature " + feature + " is stacked already");
    }
  }
  if (active_.size() >= kMaxFeatures) {
    throw Error(ErrorCode::InvalidArgument,
                "at most " + std::to_string(kMaxFeatures) + " features per task");
  }
  if (f == &owner_) throw Error(ErrorCode::Cycle, "a task cannot stack itself");
  checkFeature(*f);
  checkNoCycle(*f);
  Slot& slot = slotFor(feature, hasOutput(*f, "errordot", ValueType::Vector));
  try {
    plug(slot, feature);
  } catch (...) {
    unplug(slot);
    throw;
  }
  active_.push_back(&slot);
}

void FeatureStack::remove(const std::string& feature) {
  auto it = std::find_if(active_.begin(), active_.end(),
                         [&](const Slot* s) { return s->feature == feature; });
  if (it == active_.end()) {
    std::string list;
    for (const Slot* s : active_) list += (list.empty() ? "" : ", ") + s->feature;
    throw Error(ErrorCode::NotFound, "feature " + feature + " is not stacked (features: " +
                                         (list.empty() ? "none" : list) + ")");
  }
  unplug(**it);
  active_.erase(it);
}

void FeatureStack::clear() {
  for (Slot* s : active_) unplug(*s);
  active_.clear();
}

std::vector<std::string> FeatureStack::names() const {
  std::vector<std::string> out;
  for (const Slot* s : active_) out.push_back(s->feature);
  return out;
}

void FeatureStack::setNeedErrordot(bool need) {
  if (need) {
    for (const Slot* s : active_) {
      if (!s->errordot || s->errordot->source() == nullptr) {
        throw Error(ErrorCode::NotFound,
                    "feature " + s->feature + " has no errordot output: feed-forward needs one");
      }
    }
  }
  needErrordot_ = need;
}

std::vector<SignalBase*> FeatureStack::errorInputs() const {
  std::vector<SignalBase*> out;
  for (const Slot* s : active_) out.push_back(s->error.get());
  return out;
}

std::vector<SignalBase*> FeatureStack::errorAndJacobianInputs() const {
  std::vector<SignalBase*> out = errorInputs();
  for (const Slot* s : active_) out.push_back(s->jacobian.get());
  return out;
}

std::vector<SignalBase*> FeatureStack::errorAndErrordotInputs() const {
  std::vector<SignalBase*> out = errorInputs();
  for (const Slot* s : active_) {
    if (s->errordot && s->errordot->source() != nullptr) out.push_back(s->errordot.get());
  }
  return out;
}

void FeatureStack::stackError(Vector& out, Time t) const {
  Eigen::Index m = 0;
  for (const Slot* s : active_) m += (*s->error)(t).size();
  out.resize(m);  // allocates only when the total size changed
  Eigen::Index row = 0;
  for (const Slot* s : active_) {
    const Vector& e = s->error->value();
    out.segment(row, e.size()) = e;
    row += e.size();
  }
}

void FeatureStack::stackJacobian(Matrix& out, Time t) const {
  Eigen::Index rows = 0;
  Eigen::Index cols = -1;
  for (const Slot* s : active_) {
    const Matrix& j = (*s->jacobian)(t);
    const Eigen::Index m = (*s->error)(t).size();
    if (j.rows() != m) {
      owner_.reportFault(s->jacobian.get(), ErrorCode::InvalidArgument,
                         "feature %s: jacobian has %lld rows but error has size %lld",
                         s->feature.c_str(), static_cast<long long>(j.rows()),
                         static_cast<long long>(m));
      return;
    }
    if (cols >= 0 && j.cols() != cols) {
      owner_.reportFault(s->jacobian.get(), ErrorCode::InvalidArgument,
                         "feature %s: jacobian has %lld columns, expected %lld as the features "
                         "before it",
                         s->feature.c_str(), static_cast<long long>(j.cols()),
                         static_cast<long long>(cols));
      return;
    }
    cols = j.cols();
    rows += m;
  }
  if (active_.size() == 1) {
    out = active_.front()->jacobian->value();  // one contiguous copy, not one per column
    return;
  }
  out.resize(rows, std::max<Eigen::Index>(cols, 0));
  Eigen::Index row = 0;
  for (const Slot* s : active_) {
    const Matrix& j = s->jacobian->value();
    out.middleRows(row, j.rows()) = j;
    row += j.rows();
  }
}

void FeatureStack::stackErrordot(Vector& out, Time t) const {
  Eigen::Index m = 0;
  for (const Slot* s : active_) m += (*s->error)(t).size();
  out.resize(m);
  Eigen::Index row = 0;
  for (const Slot* s : active_) {
    const Eigen::Index n = s->error->value().size();
    if (s->errordot && s->errordot->source() != nullptr) {
      const Vector& d = (*s->errordot)(t);
      if (d.size() != n) {
        owner_.reportFault(s->errordot.get(), ErrorCode::InvalidArgument,
                           "feature %s: errordot has size %lld but error has size %lld",
                           s->feature.c_str(), static_cast<long long>(d.size()),
                           static_cast<long long>(n));
        return;
      }
      out.segment(row, n) = d;
    } else {
      out.segment(row, n).setZero();
    }
    row += n;
  }
}

}  // namespace sot::tasks
