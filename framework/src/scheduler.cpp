#include "sot/scheduler.hpp"

#include <algorithm>
#include <cstdio>

#include "sot/error.hpp"

namespace sot {

void Scheduler::addSignal(SignalBase& s) {
  if (s.entity() == nullptr || pool_.find(s.entity()->name()) != s.entity()) {
    throw Error(ErrorCode::NotFound, "signal " + s.fullName() + " is not in the pool");
  }
  addSignal(s.fullName());
}

void Scheduler::addSignal(const std::string& path) {
  pool_.signal(path);
  if (std::find(extra_.begin(), extra_.end(), path) == extra_.end()) extra_.push_back(path);
}

void Scheduler::removeSignal(SignalBase& s) { removeSignal(s.fullName()); }

void Scheduler::removeSignal(const std::string& path) {
  extra_.erase(std::remove(extra_.begin(), extra_.end(), path), extra_.end());
}

void Scheduler::visit(SignalBase* s, std::vector<SignalBase*>& path) {
  if (!marks_.insert(s).second) return;
  path.push_back(s);
  if (s->direction() == Direction::In) {
    if (s->status() == SignalStatus::Unplugged) {
      std::string chain;
      for (auto it = path.rbegin(); it != path.rend(); ++it) {
        chain += (chain.empty() ? "" : " <- needed by ") + (*it)->fullName();
      }
      throw Error(ErrorCode::NotPlugged,
                  "signal " + s->fullName() + " is not plugged and has no value (" + chain + ")");
    }
    if (s->source() != nullptr) visit(s->source(), path);
  } else if (s->hasFunction()) {
    // An output set constant needs none of its inputs; it stays listed (update() skips it), and
    // after restoreCallback() its inputs are read lazily until the next compile() checks them.
    if (s->status() != SignalStatus::Constant) {
      for (SignalBase* dep : s->dependencies()) visit(dep, path);
    }
    order_.push_back(s);
  }
  path.pop_back();
}

void Scheduler::compile() {
  std::vector<SignalBase*> order;
  std::vector<Entity*> periodic;
  order_.swap(order);
  marks_.clear();
  try {
    std::vector<SignalBase*> path;
    for (Entity* e : pool_.entities()) {
      for (SignalBase* s : e->tickSignals()) visit(s, path);
      if (e->isPeriodic()) periodic.push_back(e);
    }
    // Signals of deleted entities leave the schedule with them.
    for (const std::string& name : extra_) {
      std::size_t dot = name.find('.');
      Entity* e = pool_.find(name.substr(0, dot));
      SignalBase* s = e ? e->findSignal(name.substr(dot + 1)) : nullptr;
      if (s != nullptr) visit(s, path);
    }
    const std::vector<ValidationIssue> issues = validate();
    if (!issues.empty()) {
      std::string text;
      for (const ValidationIssue& i : issues) text += (text.empty() ? "" : "; ") + i.text();
      throw Error(ErrorCode::InvalidArgument, text);
    }
  } catch (...) {
    order_.swap(order);
    marks_.clear();
    throw;
  }
  periodic_.swap(periodic);
  marks_.clear();
  generation_ = pool_.generation();
  // The refusal of a stale schedule is over; a latched fault is not.
  if (!faulted_) {
    fault_ = Fault();
    text_[0] = '\0';
  }
}

std::vector<ValidationIssue> Scheduler::validate() const {
  ValidationContext ctx;
  for (const Entity* e : pool_.entities()) e->validate(ctx);
  return ctx.issues();
}

void Scheduler::clearFault() noexcept {
  faulted_ = false;
  fault_ = Fault();
  text_[0] = '\0';
  for (Entity* e : pool_.entities()) e->clearFault();
}

void Scheduler::onFault(Entity& entity, const Fault& fault) noexcept {
  if (faulted_) return;  // the first one is the cause; later ones follow from it
  faulted_ = true;
  fault_ = fault;
  fault_.tick = now_;
  entity.latchFault(fault_);
  formatFault(fault_, text_.data(), text_.size());
}

void Scheduler::faultFromException(const SignalBase* signal, Entity* entity, ErrorCode code,
                                   const char* what) noexcept {
  Entity* owner = signal != nullptr ? signal->entity() : entity;
  Fault f;
  f.code = code;
  if (owner != nullptr)
    std::snprintf(f.entity.data(), f.entity.size(), "%s", owner->name().c_str());
  if (signal != nullptr)
    std::snprintf(f.signal.data(), f.signal.size(), "%s", signal->name().c_str());
  std::snprintf(f.message.data(), f.message.size(), "%s", what);
  if (owner != nullptr) {
    onFault(*owner, f);
    return;
  }
  faulted_ = true;
  fault_ = f;
  fault_.tick = now_;
  formatFault(fault_, text_.data(), text_.size());
}

void Scheduler::setFrameworkFault(const char* what) noexcept {
  fault_ = Fault();
  fault_.tick = now_;
  std::snprintf(fault_.message.data(), fault_.message.size(), "%s", what);
  formatFault(fault_, text_.data(), text_.size());
}

void Scheduler::evaluate(Time t) {
  const bool caching = cachingEnabled();
  FirstFault first;
  const FaultScope scope(first);
  for (SignalBase* s : order_) {
    try {
      if (caching) {
        s->update(t);
      } else {
        s->refresh(t);
      }
    } catch (const std::exception& e) {
      const auto* err = dynamic_cast<const Error*>(&e);
      throw Error(err != nullptr ? err->code() : ErrorCode::Internal,
                  "signal " + s->fullName() + ": " + e.what());
    }
    first.rethrow();
  }
}

void Scheduler::runSafeTicks(const TickContext& ctx, std::size_t from) noexcept {
  for (std::size_t i = from; i < periodic_.size(); ++i) periodic_[i]->safeTick(ctx);
}

bool Scheduler::computeTick(const TickContext& ctx, std::size_t& ticked) noexcept {
  const SignalBase* signal = nullptr;
  Entity* entity = nullptr;
  // A component that throws anyway is a bug: still latched as a fault, never let through.
  try {
    const bool caching = cachingEnabled();
    for (SignalBase* s : order_) {
      signal = s;
      if (caching) {
        s->update(ctx.time);
      } else {
        s->refresh(ctx.time);
      }
      if (faulted_) return false;
    }
    signal = nullptr;
    for (; ticked < periodic_.size(); ++ticked) {
      entity = periodic_[ticked];
      entity->tick(ctx);
      if (faulted_) return false;
    }
  } catch (const Error& e) {
    faultFromException(signal, entity, e.code(), e.what());
  } catch (const std::exception& e) {
    faultFromException(signal, entity, ErrorCode::Internal, e.what());
  } catch (...) {
    faultFromException(signal, entity, ErrorCode::Internal, "unknown exception");
  }
  return !faulted_;
}

bool Scheduler::tick(Time t, double period) noexcept {
  now_ = t;
  // The periodic entities may be gone: a stale schedule calls nobody.
  if (generation_ != pool_.generation()) {
    setFrameworkFault("the graph changed since compile()");
    return false;
  }
  const TickContext ctx{t, period};
  if (faulted_) {
    runSafeTicks(ctx, 0);
    return false;
  }
  std::size_t ticked = 0;
  bool ok;
  {
    const FaultScope scope(*this);
    ok = computeTick(ctx, ticked);
  }
  if (!ok) runSafeTicks(ctx, ticked);
  return ok;
}

void Scheduler::safeTick(Time t, double period) noexcept {
  now_ = t;
  if (generation_ != pool_.generation()) return;
  runSafeTicks(TickContext{t, period}, 0);
}

}  // namespace sot
