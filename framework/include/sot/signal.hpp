#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <initializer_list>
#include <limits>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "sot/metadata.hpp"
#include "sot/value.hpp"

namespace sot {

class Entity;

/// Discrete time of the graph: the tick counter.
using Time = std::int64_t;
/// The time of a signal that was never computed nor set.
constexpr Time kNever = std::numeric_limits<Time>::min();

enum class Direction { In, Out };

/// computed: an output with an active callback; constant: an output whose callback was replaced
/// by a constant, or an input set to a constant; stored: an output without callback that its
/// entity writes (a state); plugged: an input read from an output; unplugged: an input with
/// neither plug nor constant.
enum class SignalStatus { Computed, Constant, Stored, Plugged, Unplugged };

const char* directionName(Direction d);
const char* statusName(SignalStatus s);

/// When a computed output is outdated (see docs/signals.md for the exact rule).
enum class Recompute {
  OnChange,   ///< only when a dependency changed since the last computation
  EveryTick,  ///< whenever time advances (time-dependent signals: sensors, clocks, generators)
};

/// Process-wide switch: with caching off, every read recomputes its signal and everything
/// upstream. Used to prove that caching changes no result; slow by design.
void setCachingEnabled(bool enabled);
bool cachingEnabled();

/// While one exists on a thread, what that thread computes is provisional: computed ahead of
/// the tick of time t (a change rehearsed, a read on request), it is recomputed at the same t
/// when one of its dependencies changes before that tick. Otherwise a signal computed at t is
/// not recomputed at t (docs/signals.md), and a change made after it would show only at t + 1.
class ProvisionalScope {
 public:
  ProvisionalScope();
  ~ProvisionalScope();
  ProvisionalScope(const ProvisionalScope&) = delete;
  ProvisionalScope& operator=(const ProvisionalScope&) = delete;

 private:
  bool previous_;
};

namespace detail {
extern bool g_caching;
extern thread_local bool t_provisional;
/// Counts changes made from outside evaluation (constants, writes, plugs). A signal found up to
/// date at time t stays so until the next change: reads at the same time skip the walk.
extern std::atomic<std::uint64_t> g_epoch;
inline std::uint64_t epoch() { return g_epoch.load(std::memory_order_relaxed); }
}  // namespace detail

/// Untyped part of a signal: identity, time stamps, plugs and dependencies.
class SignalBase {
 public:
  SignalBase(const SignalBase&) = delete;
  SignalBase& operator=(const SignalBase&) = delete;
  virtual ~SignalBase();

  const std::string& name() const { return name_; }
  Entity* entity() const { return entity_; }
  /// "entity.signal", or the bare name for a signal that has no entity.
  std::string fullName() const;
  Direction direction() const { return direction_; }
  ValueType type() const { return type_; }
  const Shape& shape() const { return shape_; }
  SignalStatus status() const;

  /// Time of the last recomputation (or of the last write for a stored value). For a plugged
  /// input, that of its source.
  Time time() const { return resolve()->time_; }
  /// Incremented on every change of the value; what dependents compare against.
  std::uint64_t version() const { return resolve()->version_; }
  /// The output this input is plugged to, or nullptr.
  SignalBase* source() const { return source_; }
  /// Inputs currently plugged to this output.
  const std::vector<SignalBase*>& consumers() const { return consumers_; }
  /// Signals this output's callback reads.
  std::vector<SignalBase*> dependencies() const;

  Recompute policy() const { return policy_; }
  Time period() const { return period_; }
  /// Recompute at most every `ticks` ticks (1 = whenever outdated).
  void setPeriod(Time ticks);

  /// Brings the signal up to date for time t (recomputes it and what it depends on if outdated).
  void refresh(Time t) {
    if (hasCallback_ &&
        (t != checked_ || checkedEpoch_ != detail::epoch() || !detail::g_caching || provisional_)) {
      refreshSlow(t);
    }
  }
  /// Like refresh(t), but assumes every dependency is already up to date for t (the scheduler
  /// calls signals in dependency order).
  void update(Time t) {
    if (hasCallback_ && (t != checked_ || checkedEpoch_ != detail::epoch() || provisional_)) {
      updateSlow(t);
    }
  }
  /// True when a read at time t would recompute this signal.
  bool isOutdated(Time t) const;

  /// Untyped access for the API, the loader and tools: the value at time t (recomputed first if
  /// outdated). Throws sot::Error on bad input, and the first fault that a computation reported
  /// on the way (with its code and "signal ENTITY.SIGNAL: message").
  Value read(Time t);
  virtual Value peek() const = 0;
  /// What peek() returns, copied into `out` without building a Value: no heap allocation when
  /// `out` already holds this signal's type and size (see Value::assignInPlace, whose result it
  /// returns). For snapshots taken on the real-time loop.
  virtual bool copyValueTo(Value& out) const = 0;
  /// Sets a constant (checked against type and shape): an output's callback is disabled, an
  /// input is unplugged.
  virtual void setValue(const Value& value) = 0;
  /// Both stored outputs of the same type: takes `other`'s value and time (a graph replaced by
  /// an equivalent one keeps its entities' state). False, changing nothing, otherwise.
  virtual bool takeStored(const SignalBase& other) = 0;
  /// Plugs this input to `from` (type-checked, refuses cycles).
  void plug(SignalBase& from);
  /// Unplugs this input; it falls back to its constant if it has one.
  void unplug();
  /// Re-enables the callback of an output that was set to a constant.
  void restoreCallback();
  bool hasFunction() const { return hasFunction_; }

  /// An input its own entity plugs, from its parameters (a task's inputs from the features it
  /// names): graph listings show its plug, descriptor exports leave it to the parameters.
  bool managed() const { return managed_; }
  void setManaged(bool managed) { managed_ = managed; }

  /// What the signal is for, as its entity declares it for clients (docs/protocol.md).
  const Metadata& metadata() const { return metadata_; }
  SignalBase& addRole(const std::string& role) {
    metadata_.addRole(role);
    return *this;
  }
  SignalBase& setProperty(const std::string& key, std::string value) {
    metadata_.setProperty(key, std::move(value));
    return *this;
  }

 protected:
  SignalBase(Entity* entity, std::string name, Direction direction, ValueType type, Shape shape);

  const SignalBase* resolve() const { return source_ ? source_ : this; }
  void setDependencies(std::initializer_list<SignalBase*> deps, Recompute policy) {
    setDependencies(deps.begin(), deps.size(), policy);
  }
  /// For entities whose inputs are known only at run time (a task's features, a solver's tasks).
  void setDependencies(const std::vector<SignalBase*>& deps, Recompute policy) {
    setDependencies(deps.data(), deps.size(), policy);
  }
  void setDependencies(SignalBase* const* deps, std::size_t n, Recompute policy);
  /// A change made from outside evaluation (constant, write, plug).
  void markChanged(Time t) {
    time_ = t;
    ++version_;
    detail::g_epoch.fetch_add(1, std::memory_order_relaxed);
  }
  void setFunctionActive(bool active);
  virtual void compute(Time t) = 0;
  /// read() without the fault scope.
  virtual Value readValue(Time t) = 0;

  bool hasConstant_ = false;
  bool managed_ = false;

 private:
  struct Dependency {
    SignalBase* signal;
    const SignalBase* seenNode;
    std::uint64_t seenVersion;
  };

  void refreshSlow(Time t);
  void updateSlow(Time t);
  bool withinPeriod(Time t) const { return time_ != kNever && t < time_ + period_; }
  /// Up to date for t without looking further: within its period, and not a provisional value
  /// of t (which a changed dependency may still outdate).
  bool settled(Time t) const { return withinPeriod(t) && !(provisional_ && time_ == t); }
  /// To be recomputed at t, its dependencies being up to date.
  bool due(Time t) const;
  bool dependencyChanged() const;
  bool needsRecompute() const;
  /// Recomputes when due, else confirms a provisional value outside a scope.
  void settle(Time t);
  void recompute(Time t);
  void checkNoCycle(const SignalBase& from) const;
  void detachFromSource();

  Time time_ = kNever;
  Time checked_ = kNever;
  std::uint64_t checkedEpoch_ = 0;
  std::uint64_t version_ = 0;
  bool hasCallback_ = false;
  bool hasFunction_ = false;
  bool provisional_ = false;
  Recompute policy_ = Recompute::OnChange;
  Time period_ = 1;
  std::vector<Dependency> deps_;
  SignalBase* source_ = nullptr;
  std::vector<SignalBase*> consumers_;
  Entity* entity_;
  std::string name_;
  Direction direction_;
  ValueType type_;
  Shape shape_;
  Metadata metadata_;
};

template <class T>
class Input;

namespace detail {
[[noreturn]] void throwNotPlugged(const SignalBase& s);
void checkSettable(const SignalBase& s, const Value& v);
/// Throws sot::Error (NotPlugged) if computing `s` would read an unplugged input.
void checkReadable(const SignalBase& s);
/// What an output holds before its first computation or write: Eigen leaves fixed-size
/// matrices uninitialised, so a pose starts as the identity.
template <class T>
T initialValue() {
  if constexpr (std::is_same_v<T, Homogeneous>) {
    return Homogeneous::Identity();
  } else {
    return T{};
  }
}
}  // namespace detail

/// An output signal: computed by a callback from declared dependencies, or constant.
template <class T>
class Output : public SignalBase {
 public:
  /// Writes the new value into its argument (already sized from the previous call, so a
  /// callback that keeps sizes allocates nothing).
  using Function = std::function<void(T&, Time)>;

  /// A stored output: its entity writes it (write()), or it is set constant.
  Output(Entity* entity, std::string name, Shape shape = {})
      : SignalBase(entity, std::move(name), Direction::Out, ValueTraits<T>::type, shape) {}

  /// A computed output. `deps` lists every signal the callback reads; Recompute::EveryTick for a
  /// signal that changes with time alone.
  Output(Entity* entity, std::string name, Function fn, std::initializer_list<SignalBase*> deps,
         Recompute policy = Recompute::OnChange, Shape shape = {})
      : Output(entity, std::move(name), shape) {
    setFunction(std::move(fn), deps, policy);
  }

  void setFunction(Function fn, std::initializer_list<SignalBase*> deps,
                   Recompute policy = Recompute::OnChange) {
    fn_ = std::move(fn);
    setDependencies(deps, policy);
    setFunctionActive(true);
  }
  /// The same with a list built at run time.
  void setFunction(Function fn, const std::vector<SignalBase*>& deps,
                   Recompute policy = Recompute::OnChange) {
    fn_ = std::move(fn);
    setDependencies(deps, policy);
    setFunctionActive(true);
  }

  /// The value at time t (recomputed first if outdated).
  const T& operator()(Time t) {
    refresh(t);
    return value_;
  }
  /// The last value, without recomputation.
  const T& value() const { return value_; }

  /// Sets a constant and disables the callback.
  void setConstant(const T& v) {
    setFunctionActive(false);
    value_ = v;
    hasConstant_ = true;
    markChanged(time());
  }
  /// The entity's own write of a stored output at time t.
  void write(const T& v, Time t) {
    value_ = v;
    markChanged(t);
  }
  /// In-place write access for a stored output; call commit(t) afterwards.
  T& mutableValue() { return value_; }
  void commit(Time t) { markChanged(t); }

  Value peek() const override { return Value(value_); }
  bool copyValueTo(Value& out) const override { return out.assignInPlace(value_); }
  void setValue(const Value& v) override;
  bool takeStored(const SignalBase& other) override {
    if (other.type() != type() || other.direction() != Direction::Out ||
        status() != SignalStatus::Stored || other.status() != SignalStatus::Stored) {
      return false;
    }
    // Output<int> and Output<int64_t> share a ValueType: check the C++ type too.
    const auto* same = dynamic_cast<const Output<T>*>(&other);
    if (same == nullptr) return false;
    value_ = same->value_;
    markChanged(other.time());
    return true;
  }

 protected:
  void compute(Time t) override { fn_(value_, t); }
  Value readValue(Time t) override {
    detail::checkReadable(*this);
    return Value((*this)(t));
  }

 private:
  friend class Input<T>;
  Function fn_;
  T value_ = detail::initialValue<T>();
};

/// An input signal: plugged to an output of the same type, or set to a constant.
template <class T>
class Input : public SignalBase {
 public:
  Input(Entity* entity, std::string name, Shape shape = {})
      : SignalBase(entity, std::move(name), Direction::In, ValueTraits<T>::type, shape) {}
  Input(Entity* entity, std::string name, const T& initial, Shape shape = {})
      : Input(entity, std::move(name), shape) {
    setConstant(initial);
  }

  /// The value at time t: the source's (brought up to date) or the constant. An unplugged input
  /// without constant reads as a default value; the scheduler refuses such graphs beforehand.
  const T& operator()(Time t) {
    SignalBase* src = source();
    if (src == nullptr) return constant_;
    auto* out = static_cast<Output<T>*>(src);
    out->refresh(t);
    return out->value_;
  }
  const T& value() const {
    const SignalBase* src = source();
    return src ? static_cast<const Output<T>*>(src)->value_ : constant_;
  }

  void plug(Output<T>& from) { SignalBase::plug(from); }
  /// Sets a constant; unplugs the input.
  void setConstant(const T& v) {
    unplug();
    constant_ = v;
    hasConstant_ = true;
    markChanged(time());
  }

  Value peek() const override { return Value(value()); }
  bool copyValueTo(Value& out) const override { return out.assignInPlace(value()); }
  void setValue(const Value& v) override;
  bool takeStored(const SignalBase&) override { return false; }

 protected:
  void compute(Time) override {}
  Value readValue(Time t) override;

 private:
  T constant_{};
};

template <class T>
void Output<T>::setValue(const Value& v) {
  detail::checkSettable(*this, v);
  setConstant(ValueTraits<T>::from(v));
}

template <class T>
Value Input<T>::readValue(Time t) {
  detail::checkReadable(*this);
  return Value((*this)(t));
}

template <class T>
void Input<T>::setValue(const Value& v) {
  detail::checkSettable(*this, v);
  setConstant(ValueTraits<T>::from(v));
}

}  // namespace sot
