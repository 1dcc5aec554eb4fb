#include "sot/signal.hpp"

#include <algorithm>
#include <unordered_set>

#include "sot/entity.hpp"
#include "sot/error.hpp"
#include "sot/fault.hpp"

namespace sot {

namespace detail {
bool g_caching = true;
thread_local bool t_provisional = false;
std::atomic<std::uint64_t> g_epoch{0};

void throwNotPlugged(const SignalBase& s) {
  throw Error(ErrorCode::NotPlugged, "signal " + s.fullName() + " is not plugged and has no value");
}

void checkReadable(const SignalBase& s) {
  std::vector<const SignalBase*> stack{&s};
  std::unordered_set<const SignalBase*> visited;
  while (!stack.empty()) {
    const SignalBase* node = stack.back();
    stack.pop_back();
    if (!visited.insert(node).second) continue;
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

ProvisionalScope::ProvisionalScope() : previous_(detail::t_provisional) {
  detail::t_provisional = true;
}
ProvisionalScope::~ProvisionalScope() { detail::t_provisional = previous_; }

void setCachingEnabled(bool enabled) { detail::g_caching = enabled; }
bool cachingEnabled() { return detail::g_caching; }

const char* directionName(Direction d) { return d == Direction::In ? "in" : "out"; }

const char* statusName(SignalStatus s) {
  switch (s) {
    case SignalStatus::Computed:
      return "computed";
    case SignalStatus::Constant:
      return "constant";
    case SignalStatus::Stored:
      return "stored";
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
  detail::g_epoch.fetch_add(1, std::memory_order_relaxed);
  if (entity_ != nullptr) entity_->removeSignal(*this);
}

Value SignalBase::read(Time t) {
  return throwingFaults([&] { return readValue(t); });
}

std::string SignalBase::fullName() const {
  return entity_ == nullptr ? name_ : entity_->name() + "." + name_;
}

SignalStatus SignalBase::status() const {
  if (direction_ == Direction::Out) {
    if (hasCallback_) return SignalStatus::Computed;
    return hasFunction_ ? SignalStatus::Constant : SignalStatus::Stored;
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

void SignalBase::setDependencies(SignalBase* const* deps, std::size_t n, Recompute policy) {
  deps_.clear();
  for (SignalBase* const* it = deps; it != deps + n; ++it) {
    SignalBase* d = *it;
    if (d == nullptr || d == this) {
      throw Error(ErrorCode::InvalidArgument,
                  "signal " + fullName() + ": invalid dependency (null or itself)");
    }
    // A signal of another entity could be deleted under us: reach it through a plugged input.
    if (d->entity_ != entity_) {
      throw Error(ErrorCode::InvalidArgument, "signal " + fullName() + " cannot depend on " +
                                                  d->fullName() + ", a signal of another entity");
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
  detail::g_epoch.fetch_add(1, std::memory_order_relaxed);
}

void SignalBase::restoreCallback() {
  if (direction_ == Direction::Out && hasFunction_ && !hasCallback_) {
    setFunctionActive(true);
    hasConstant_ = false;
  }
}

bool SignalBase::dependencyChanged() const {
  for (const Dependency& d : deps_) {
    const SignalBase* node = d.signal->resolve();
    if (node != d.seenNode || node->version_ != d.seenVersion) return true;
  }
  return false;
}

bool SignalBase::needsRecompute() const {
  return time_ == kNever || policy_ == Recompute::EveryTick || dependencyChanged();
}

bool SignalBase::due(Time t) const {
  if (!withinPeriod(t)) return needsRecompute();
  // A provisional value of t: only what changed since makes it stale, not its policy.
  return provisional_ && time_ == t && dependencyChanged();
}

bool SignalBase::isOutdated(Time t) const {
  if (!hasCallback_) return false;
  if (!detail::g_caching) return period_ == 1 || !settled(t);
  if (settled(t)) return false;
  if (due(t)) return true;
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
  time_ = t;
  provisional_ = detail::t_provisional;
  ++version_;
}

void SignalBase::refreshSlow(Time t) {
  if (!detail::g_caching) {
    // Every read recomputes; a period is part of the semantics, not a cache, and still holds.
    if (period_ == 1 || !settled(t)) recompute(t);
    return;
  }
  checked_ = t;
  checkedEpoch_ = detail::epoch();
  if (settled(t)) return;  // with period 1: t <= s.t, not outdated
  for (const Dependency& d : deps_) {
    SignalBase* src = d.signal->source_ ? d.signal->source_ : d.signal;
    src->refresh(t);
  }
  settle(t);
}

void SignalBase::updateSlow(Time t) {
  checked_ = t;
  checkedEpoch_ = detail::epoch();
  settle(t);
}

void SignalBase::settle(Time t) {
  if (due(t)) {
    recompute(t);
  } else if (!detail::t_provisional) {
    // Found current outside a scope (by the tick): computed at t for good, as if just now.
    provisional_ = false;
  }
}

void SignalBase::checkNoCycle(const SignalBase& from) const {
  // Walk upstream from `from`; reaching this input means the plug would close a loop.
  std::vector<std::pair<const SignalBase*, std::size_t>> stack{{&from, 0}};
  std::unordered_set<const SignalBase*> visited;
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
    if (visited.insert(up).second) stack.push_back({up, 0});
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
  detail::g_epoch.fetch_add(1, std::memory_order_relaxed);
}

void SignalBase::unplug() { detachFromSource(); }

void SignalBase::detachFromSource() {
  if (source_ == nullptr) return;
  auto& list = source_->consumers_;
  list.erase(std::remove(list.begin(), list.end(), this), list.end());
  source_ = nullptr;
  ++version_;
  detail::g_epoch.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace sot
