#include "sot/signal.hpp"

#include <algorithm>

#include "sot/entity.hpp"
#include "sot/error.hpp"

namespace sot {

namespace detail {
bool g_caching = true;

void throwNotPlugged(const SignalBase& s) {
  throw Error(ErrorCode::NotPlugged, "signal " + s.fullName() + " is not plugged and has no value");
}

void checkReadable(const SignalBase& s) {
  std::vector<const SignalBase*> stack{&s};
  std::vector<const SignalBase*> visited;
  while (!stack.empty()) {
    const SignalBase* node = stack.back();
    stack.pop_back();
    if (std::find(visited.begin(), visited.end(), node) != visited.end()) continue;
    visited.push_back(node);
    if (node->direction() == Direction::In) {
      if (node->status() == SignalStatus::Unplugged) throwNotPlugged(*node);
      if (node->source() != nullptr) stack.push_back(node->source());
    } else if (node->status() == SignalStatus::Computed) {
      for (const SignalBase* dep : node->dependencies()) stack.push_back(dep);
    }
  }
}

void checkSettable(const SignalBase& s, const Value& v) {
  checkValue(v, s.type(), s.shape(), "signal " + s.fullName());
}
}  // namespace detail

void setCachingEnabled(bool enabled) { detail::g_caching = enabled; }
bool cachingEnabled() { return detail::g_caching; }

const char* directionName(Direction d) { return d == Direction::In ? "in" : "out"; }

const char* statusName(SignalStatus s) {
  switch (s) {
    case SignalStatus::Computed:
      return "computed";
    case SignalStatus::Constant:
      return "constant";
    case SignalStatus::Plugged:
      return "plugged";
    case SignalStatus::Unplugged:
      return "unplugged";
  }
  return "?";
}

SignalBase::SignalBase(Entity* entity, std::string name, Direction direction, ValueType type,
                       Shape shape)
    : entity_(entity), name_(std::move(name)), direction_(direction), type_(type), shape_(shape) {
  if (entity_ != nullptr) entity_->addSignal(*this);
}

SignalBase::~SignalBase() {
  detachFromSource();
  for (SignalBase* consumer : consumers_) {
    consumer->source_ = nullptr;
    ++consumer->version_;
  }
  if (entity_ != nullptr) entity_->removeSignal(*this);
}

std::string SignalBase::fullName() const {
  return entity_ == nullptr ? name_ : entity_->name() + "." + name_;
}

SignalStatus SignalBase::status() const {
  if (direction_ == Direction::Out) {
    return hasCallback_ ? SignalStatus::Computed : SignalStatus::Constant;
  }
  if (source_ != nullptr) return SignalStatus::Plugged;
  return hasConstant_ ? SignalStatus::Constant : SignalStatus::Unplugged;
}

std::vector<SignalBase*> SignalBase::dependencies() const {
  std::vector<SignalBase*> out;
  out.reserve(deps_.size());
  for (const Dependency& d : deps_) out.push_back(d.signal);
  return out;
}

void SignalBase::setPeriod(Time ticks) {
  if (ticks < 1) {
    throw Error(
        ErrorCode::InvalidArgument,
        "signal " + fullName() + ": period must be at least 1 tick, got " + std::to_string(ticks));
  }
  period_ = ticks;
}

void SignalBase::setDependencies(std::initializer_list<SignalBase*> deps, Recompute policy) {
  deps_.clear();
  for (SignalBase* d : deps) {
    if (d == nullptr || d == this) {
      throw Error(ErrorCode::InvalidArgument,
                  "signal " + fullName() + ": invalid dependency (null or itself)");
    }
    deps_.push_back({d, nullptr, 0});
  }
  policy_ = policy;
}

void SignalBase::setFunctionActive(bool active) {
  if (active) hasFunction_ = true;
  hasCallback_ = active && hasFunction_;
  checked_ = kNever;
  if (active) time_ = kNever;
}

void SignalBase::restoreCallback() {
  if (direction_ == Direction::Out && hasFunction_ && !hasCallback_) {
    setFunctionActive(true);
    hasConstant_ = false;
  }
}

bool SignalBase::needsRecompute(Time t) const {
  if (time_ == kNever) return true;
  if (t < time_ + period_) return false;
  if (policy_ == Recompute::EveryTick) return true;
  for (const Dependency& d : deps_) {
    const SignalBase* node = d.signal->resolve();
    if (node != d.seenNode || node->version_ != d.seenVersion) return true;
  }
  return false;
}

bool SignalBase::isOutdated(Time t) const {
  if (!hasCallback_) return false;
  if (!detail::g_caching) return true;
  if (t <= checked_) return false;
  if (time_ != kNever && t < time_ + period_) return false;
  if (needsRecompute(t)) return true;
  for (const Dependency& d : deps_) {
    if (d.signal->resolve()->isOutdated(t)) return true;
  }
  return false;
}

void SignalBase::recompute(Time t) {
  compute(t);
  for (Dependency& d : deps_) {
    d.seenNode = d.signal->resolve();
    d.seenVersion = d.seenNode->version_;
  }
  markChanged(t);
}

void SignalBase::refreshSlow(Time t) {
  if (!detail::g_caching) {
    recompute(t);
    return;
  }
  checked_ = t;
  if (time_ != kNever && t < time_ + period_) return;
  for (const Dependency& d : deps_) {
    SignalBase* src = d.signal->source_ ? d.signal->source_ : d.signal;
    src->refresh(t);
  }
  if (needsRecompute(t)) recompute(t);
}

void SignalBase::updateSlow(Time t) {
  checked_ = t;
  if (needsRecompute(t)) recompute(t);
}

void SignalBase::checkNoCycle(const SignalBase& from) const {
  // Walk upstream from `from`; reaching this input means the plug would close a loop.
  std::vector<std::pair<const SignalBase*, std::size_t>> stack{{&from, 0}};
  std::vector<const SignalBase*> visited;
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    if (node == this) {
      std::string cycle = fullName();
      for (auto it = stack.rbegin() + 1; it != stack.rend(); ++it) {
        cycle += " -> " + it->first->fullName();
      }
      cycle += " -> " + fullName();
      throw Error(ErrorCode::Cycle, "plugging " + from.fullName() + " into " + fullName() +
                                        " would close a cycle: " + cycle);
    }
    std::vector<const SignalBase*> ups;
    if (node->source_ != nullptr) ups.push_back(node->source_);
    for (const Dependency& d : node->deps_) ups.push_back(d.signal);
    if (next >= ups.size()) {
      stack.pop_back();
      continue;
    }
    const SignalBase* up = ups[next++];
    if (std::find(visited.begin(), visited.end(), up) != visited.end()) continue;
    visited.push_back(up);
    stack.push_back({up, 0});
  }
}

void SignalBase::plug(SignalBase& from) {
  if (direction_ != Direction::In) {
    throw Error(ErrorCode::InvalidArgument, "cannot plug into " + fullName() + ": it is an output");
  }
  if (from.direction_ != Direction::Out) {
    throw Error(ErrorCode::InvalidArgument, "cannot plug " + from.fullName() + " into " +
                                                fullName() +
                                                ": the source must be an output signal");
  }
  if (from.type_ != type_) {
    throw Error(ErrorCode::TypeMismatch, "cannot plug " + from.fullName() + " (" +
                                             typeName(from.type_) + ") into " + fullName() + " (" +
                                             typeName(type_) + "): types differ");
  }
  checkNoCycle(from);
  detachFromSource();
  source_ = &from;
  from.consumers_.push_back(this);
}

void SignalBase::unplug() { detachFromSource(); }

void SignalBase::detachFromSource() {
  if (source_ == nullptr) return;
  auto& list = source_->consumers_;
  list.erase(std::remove(list.begin(), list.end(), this), list.end());
  source_ = nullptr;
  ++version_;
}

}  // namespace sot
