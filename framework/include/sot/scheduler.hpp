#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <unordered_set>
#include <vector>

#include "sot/fault.hpp"
#include "sot/pool.hpp"
#include "sot/validation.hpp"

namespace sot {

/// Evaluates a pool tick by tick. compile() sorts, once, every computed signal that the tick
/// needs (the entities' tick signals and the extra ones added here) so that each is brought up
/// to date at most once per tick, dependencies first; then the periodic entities' tick hooks
/// run in pool order. tick() allocates nothing, takes no lock and never throws: entities report
/// faults through their channel (Entity::reportFault), which the scheduler latches.
class Scheduler : private FaultSink {
 public:
  explicit Scheduler(Pool& pool) : pool_(pool) {}

  /// Also evaluate this signal of the pool at every tick (upstream's device.before.addSignal).
  /// Kept by name: deleting its entity drops it at the next compile(). Throws sot::Error if
  /// the signal is not in the pool.
  void addSignal(SignalBase& s);
  void addSignal(const std::string& path);
  void removeSignal(SignalBase& s);
  void removeSignal(const std::string& path);

  /// Builds the schedule, then lets every entity validate its inputs (Entity::validate).
  /// Throws sot::Error: NotPlugged naming an input that a scheduled signal needs and that has
  /// neither plug nor constant, with the chain that needs it; InvalidArgument listing what
  /// validate() found. Call again after any change of the graph's topology. A latched fault
  /// stays latched.
  void compile();
  /// What the entities' validate() find in the graph as it is now, in pool order.
  std::vector<ValidationIssue> validate() const;

  /// Computes tick t. Returns false when a fault is latched: the entity that reported it (or
  /// threw anyway) stopped the tick there; fault() and lastFault() name it, it stays latched
  /// until clearFault(), and the periodic entities whose tick had not run get safeTick(). While
  /// latched, tick() computes no signal and only calls every periodic entity's safeTick(). Also
  /// false, computing nothing, when entities were added, removed or plugged through the pool
  /// since compile() (that is not latched: compile() again).
  bool tick(Time t, double period) noexcept;
  /// Only the periodic entities' safe actions (safeTick), computing nothing: what a tick does
  /// while a fault is latched (the runtime calls it while its own fault is latched).
  void safeTick(Time t, double period) noexcept;
  /// Computes the schedule's signals for time t as tick(t) would, without the periodic
  /// entities' ticks and without latching a fault: throws sot::Error naming the signal that
  /// failed (with the failure's code). Called between two ticks inside a ProvisionalScope, it
  /// rehearses the next tick (the API does, before accepting a change).
  void evaluate(Time t);
  bool faulted() const { return faulted_; }
  /// True when entities were added, removed or plugged through the pool since compile().
  bool stale() const { return generation_ != pool_.generation(); }
  /// Clears the latched fault, on the entities of the pool too.
  void clearFault() noexcept;

  const std::vector<SignalBase*>& schedule() const { return order_; }
  /// The signals added with addSignal(), as "entity.signal".
  const std::vector<std::string>& extraSignals() const { return extra_; }
  const std::vector<Entity*>& periodicEntities() const { return periodic_; }
  /// The latched fault (or the stale schedule's refusal) as text; empty when none.
  const char* fault() const { return text_.data(); }
  /// The latched fault (or the stale schedule's refusal); empty() when none.
  const Fault& lastFault() const { return fault_; }

 private:
  void visit(SignalBase* s, std::vector<SignalBase*>& path);
  void onFault(Entity& entity, const Fault& fault) noexcept override;
  void faultFromException(const SignalBase* signal, Entity* entity, ErrorCode code,
                          const char* what) noexcept;
  void setFrameworkFault(const char* what) noexcept;
  void runSafeTicks(const TickContext& ctx, std::size_t from) noexcept;
  bool computeTick(const TickContext& ctx, std::size_t& ticked) noexcept;

  Pool& pool_;
  std::vector<std::string> extra_;
  std::vector<SignalBase*> order_;
  std::unordered_set<const SignalBase*> marks_;
  std::vector<Entity*> periodic_;
  std::uint64_t generation_ = 0;
  bool faulted_ = false;
  Time now_ = kNever;  ///< the tick being computed, to stamp faults
  Fault fault_;
  std::array<char, 2 * Fault::kNameSize + Fault::kMessageSize + 16> text_{};
};

}  // namespace sot
