#pragma once

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "sot/command.hpp"
#include "sot/fault.hpp"
#include "sot/params.hpp"
#include "sot/signal.hpp"
#include "sot/validation.hpp"

namespace sot {

class Pool;

/// What an entity's tick hook is told.
struct TickContext {
  Time time;      ///< the tick being computed
  double period;  ///< seconds per tick
};

struct SignalInfo {
  std::string name;
  Direction direction;
  ValueType type;
  SignalStatus status;
  std::string source;  ///< "entity.signal" when plugged, else empty
  Time time;
  Metadata metadata;
};

struct CommandInfo {
  std::string name;
  std::string doc;
  std::vector<ValueType> args;
  ValueType returns;
  bool readOnly;
};

/// Introspection as data: what upstream's help() and displaySignals() show.
struct EntityInfo {
  std::string name;
  std::string type;
  std::string doc;
  std::vector<SignalInfo> signals;
  std::vector<CommandInfo> commands;
  Metadata metadata;
  std::vector<std::string> warnings;
  /// The fault latched on this entity (empty() when none).
  Fault fault;
};

/// A named node of the graph owning signals and commands. Components derive from it and declare
/// their signals as members (they register themselves here) and their commands in the
/// constructor.
class Entity {
 public:
  explicit Entity(std::string name);
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  virtual ~Entity();

  const std::string& name() const { return name_; }
  /// The factory type name ("InvertedPendulum") and its documentation.
  const std::string& className() const { return type_; }
  const std::string& doc() const { return doc_; }

  /// Signals in declaration order.
  const std::vector<SignalBase*>& signals() const { return signals_; }
  SignalBase* findSignal(const std::string& name) const;
  /// Throws sot::Error (NotFound) naming the entity and the signal.
  SignalBase& signal(const std::string& name) const;

  const std::map<std::string, Command>& commands() const { return commands_; }
  /// What the entity is for, as it declares it for clients (docs/protocol.md).
  const Metadata& metadata() const { return metadata_; }
  /// Runs a command; throws sot::Error naming the entity, command and argument at fault.
  Value call(const std::string& command, const ValueList& args);

  /// Hands the entity its validated parameters (the deployment loader does, once, right after
  /// creation and before any plug). Throws what configure() throws.
  void applyParams(const Params& params);
  /// The parameters that would recreate the entity as it is now, for export. By default those
  /// applied; entities whose commands change their configuration override it.
  virtual Params currentParams() const { return params_; }

  EntityInfo describe() const;
  /// What the entity accepted at configuration although it is not as it should be (a robot
  /// model's unphysical inertias, for one): shown by describe() and printed by the tools.
  const std::vector<std::string>& warnings() const { return warnings_; }
  /// The upstream text listings, for terminals and logs.
  std::string help() const;
  std::string displaySignals() const;

  /// The pool holding this entity (null outside one), for entities that refer to others by
  /// name: a task to its features, the solver to its tasks.
  Pool* pool() const { return pool_; }
  /// Called once every entity of a deployment exists and is configured, before any plug:
  /// entities that name others in their parameters connect to them here. Throw sot::Error
  /// naming what is missing.
  virtual void resolve() {}

  /// Called by Scheduler::compile() once the graph is plugged, before its first tick: report
  /// into `ctx` the constant or plugged inputs whose sizes do not fit (use
  /// ValidationContext::known; an input whose value comes only with the tick is checked there).
  virtual void validate(ValidationContext& ctx) const { (void)ctx; }

  /// Lifecycle, on the thread that runs the graph, between two ticks (docs/runtime.md): onStart
  /// when the runtime's loop starts (its thread or a batch), before the first tick it computes;
  /// onStop when it stops. They may allocate; a throw is logged and latched as a fault.
  virtual void onStart() {}
  virtual void onStop() {}
  /// Back to the state the entity had after configuration (a device's initial q, an
  /// integrator's initial value, a solver's warm start), for runtime.reset. Runs between two
  /// ticks, never while the loop is running; may allocate and throw (sot::Error).
  virtual void reset() {}

  /// True for entities that act once per tick (devices, integrators, tracers).
  bool isPeriodic() const { return periodic_; }
  /// Called once per tick, after the scheduled signals of that tick are up to date. Must not
  /// allocate, lock or throw: report a fault instead (reportFault) and return.
  virtual void tick(const TickContext&) {}
  /// Called instead of tick() at every tick while a fault is latched (and at the tick that
  /// raised it, when this entity's tick had not run yet): the entity's safe action. A device
  /// holds its state; each device documents its own. Must not allocate, lock or throw; it reads
  /// no input (inputs are not brought up to date during a fault).
  virtual void safeTick(const TickContext&) noexcept {}

  /// The tick path's error channel: reports that this entity cannot compute, without throwing
  /// or allocating, then the caller returns, leaving its outputs as they were. `signal` is this
  /// entity's signal at fault (the input of the wrong size, the output that cannot be computed)
  /// or null (the tick hook); the message is printf-formatted into a fixed-size buffer. The
  /// thread's FaultScope receives it: during a tick the scheduler latches it (here too); a read
  /// on request throws it. Without a scope the entity latches it itself.
  void reportFault(const SignalBase* signal, ErrorCode code, const char* format, ...) noexcept
      __attribute__((format(printf, 4, 5)));
  /// The first fault latched on this entity since clearFault(); empty() when none.
  const Fault& fault() const { return fault_; }
  bool faulted() const { return !fault_.empty(); }
  /// Keeps `fault` unless one is latched already (the scheduler calls it during a tick).
  void latchFault(const Fault& fault) noexcept;
  void clearFault() noexcept { fault_.message[0] = '\0'; }
  /// Signals that the scheduler brings up to date at every tick, before tick hooks run.
  const std::vector<SignalBase*>& tickSignals() const { return tickSignals_; }

 protected:
  /// Reads validated parameters (types, sizes, ranges and defaults are already checked against
  /// the type's ParamSchema). Throw sot::Error for what the schema cannot express.
  virtual void configure(const Params&) {}

  void setDescription(std::string type, std::string doc);
  void setPeriodic(bool periodic) { periodic_ = periodic; }
  void addWarning(std::string text) { warnings_.push_back(std::move(text)); }
  /// Declares that `s` is evaluated at every tick (an input the tick hook reads, for instance).
  void evaluateEachTick(SignalBase& s);

  /// Returns the command as stored, to mark it read-only: `addCommand(...).setReadOnly()`.
  template <class F>
  Command& addCommand(std::string name, std::string doc, F&& f) {
    return addCommand(makeCommand(name, std::move(doc), std::forward<F>(f)));
  }
  Command& addCommand(Command command);
  /// Declares a role or a property of the entity (Metadata).
  void addRole(const std::string& role) { metadata_.addRole(role); }
  void setProperty(const std::string& key, std::string value) {
    metadata_.setProperty(key, std::move(value));
  }

 private:
  friend class SignalBase;
  friend class Factory;
  friend class Pool;
  void addSignal(SignalBase& s);
  void removeSignal(SignalBase& s);

  std::string name_;
  Pool* pool_ = nullptr;
  std::string type_;
  std::string doc_;
  bool periodic_ = false;
  Params params_;
  Fault fault_;
  std::vector<SignalBase*> signals_;
  std::vector<SignalBase*> tickSignals_;
  std::vector<std::string> warnings_;
  std::map<std::string, Command> commands_;
  Metadata metadata_;
};

}  // namespace sot
