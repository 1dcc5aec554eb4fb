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
  } catch (...) {
    order_.swap(order);
    throw;
  }
  periodic_.swap(periodic);
  marks_.clear();
  generation_ = pool_.generation();
  clearFault();
}

void Scheduler::clearFault() {
  faulted_ = false;
  fault_[0] = '\0';
}

void Scheduler::setFault(const SignalBase* signal, const Entity* entity,
                         const char* what) noexcept {
  faulted_ = true;
  if (signal != nullptr) {
    const char* owner = signal->entity() ? signal->entity()->name().c_str() : "";
    std::snprintf(fault_.data(), fault_.size(), "signal %s.%s: %s", owner, signal->name().c_str(),
                  what);
  } else {
    std::snprintf(fault_.data(), fault_.size(), "entity %s: %s",
                  entity ? entity->name().c_str() : "?", what);
  }
}

void Scheduler::evaluate(Time t) {
  const bool caching = cachingEnabled();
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
  }
}

bool Scheduler::tick(Time t, double period) noexcept {
  if (faulted_) return false;
  if (generation_ != pool_.generation()) {
    std::snprintf(fault_.data(), fault_.size(), "the graph changed since compile()");
    return false;
  }
  const SignalBase* signal = nullptr;
  const Entity* entity = nullptr;
  try {
    const bool caching = cachingEnabled();
    for (SignalBase* s : order_) {
      signal = s;
      if (caching) {
        s->update(t);
      } else {
        s->refresh(t);
      }
    }
    signal = nullptr;
    const TickContext ctx{t, period};
    for (Entity* e : periodic_) {
      entity = e;
      e->tick(ctx);
    }
  } catch (const std::exception& e) {
    setFault(signal, entity, e.what());
    return false;
  } catch (...) {
    setFault(signal, entity, "unknown exception");
    return false;
  }
  return true;
}

}  // namespace sot
