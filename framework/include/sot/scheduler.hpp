#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "sot/pool.hpp"

namespace sot {

/// Evaluates a pool tick by tick. compile() sorts, once, every computed signal that the tick
/// needs (the entities' tick signals and the extra ones added here) so that each is brought up
/// to date at most once per tick, dependencies first; then the periodic entities' tick hooks
/// run in pool order. tick() allocates nothing, takes no lock and never throws.
class Scheduler {
 public:
  explicit Scheduler(Pool& pool) : pool_(pool) {}

  /// Also evaluate this signal of the pool at every tick (upstream's device.before.addSignal).
  /// Kept by name: deleting its entity drops it at the next compile(). Throws sot::Error if
  /// the signal is not in the pool.
  void addSignal(SignalBase& s);
  void addSignal(const std::string& path);
  void removeSignal(SignalBase& s);
  void removeSignal(const std::string& path);

  /// Builds the schedule. Throws sot::Error (NotPlugged) naming an input that a scheduled
  /// signal needs and that has neither plug nor constant, with the chain that needs it.
  /// Call again after any change of the graph's topology.
  void compile();

  /// Computes tick t. Returns false when a component threw: the tick stopped there, fault()
  /// names the signal or entity and the message, and the fault stays latched (later ticks
  /// compute nothing) until clearFault() or compile(). Also false, computing nothing, when
  /// entities were added, removed or plugged through the pool since compile().
  bool tick(Time t, double period) noexcept;
  /// Computes the schedule's signals for time t as tick(t) would, without the periodic
  /// entities' ticks and without latching a fault: throws sot::Error naming the signal that
  /// failed (with the failure's code). Called between two ticks inside a ProvisionalScope, it
  /// rehearses the next tick (the API does, before accepting a change).
  void evaluate(Time t);
  bool faulted() const { return faulted_; }
  /// True when entities were added, removed or plugged through the pool since compile().
  bool stale() const { return generation_ != pool_.generation(); }
  void clearFault();

  const std::vector<SignalBase*>& schedule() const { return order_; }
  /// The signals added with addSignal(), as "entity.signal".
  const std::vector<std::string>& extraSignals() const { return extra_; }
  const std::vector<Entity*>& periodicEntities() const { return periodic_; }
  const char* fault() const { return fault_.data(); }

 private:
  void visit(SignalBase* s, std::vector<SignalBase*>& path);
  void setFault(const SignalBase* signal, const Entity* entity, const char* what) noexcept;

  Pool& pool_;
  std::vector<std::string> extra_;
  std::vector<SignalBase*> order_;
  std::unordered_set<const SignalBase*> marks_;
  std::vector<Entity*> periodic_;
  std::uint64_t generation_ = 0;
  bool faulted_ = false;
  std::array<char, 512> fault_{};
};

}  // namespace sot
