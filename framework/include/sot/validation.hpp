#pragma once

#include <string>
#include <vector>

#include "sot/signal.hpp"

// Checks that entities make when the graph is compiled, before its first tick: the sizes of the
// constant and plugged inputs they need (Entity::validate, called by Scheduler::compile).

namespace sot {

class Entity;

/// One problem found: the entity, its signal at fault (short name; empty for the entity as a
/// whole) and what is wrong.
struct ValidationIssue {
  std::string entity;
  std::string signal;
  std::string message;
  /// "signal E.S: MESSAGE" or "entity E: MESSAGE".
  std::string text() const;
};

/// What Entity::validate reports into.
class ValidationContext {
 public:
  /// `signal` (of the entity being validated) does not fit: `message` says what was expected.
  void fail(const SignalBase& signal, std::string message);
  void fail(const Entity& entity, std::string message);
  const std::vector<ValidationIssue>& issues() const { return issues_; }

  /// The value the first tick will read from `input`, when it is known before that tick: the
  /// input's constant, or its source's value when the source is a constant, a stored output (a
  /// device's state) or was computed already. Null otherwise: the tick checks it.
  template <class T>
  static const T* known(const Input<T>& input) {
    const SignalBase* src = input.source();
    if (src == nullptr) return input.status() == SignalStatus::Constant ? &input.value() : nullptr;
    const SignalStatus s = src->status();
    const bool fixed = s == SignalStatus::Constant || s == SignalStatus::Stored;
    return fixed || src->time() != kNever ? &input.value() : nullptr;
  }

 private:
  std::vector<ValidationIssue> issues_;
};

}  // namespace sot
