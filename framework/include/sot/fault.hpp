#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

#include "sot/error.hpp"
#include "sot/signal.hpp"

// The tick path's error channel (docs/architecture.md, error policy): an entity that cannot
// compute reports a fault, without throwing and without allocating, and returns. The thread
// that evaluates decides what a fault means: the scheduler latches it during a tick, a read
// outside the loop turns it into a sot::Error.

namespace sot {

class Entity;

/// One fault: what, where and when, in fixed-size buffers (texts are truncated to fit). Trivially
/// copyable: the runtime publishes it in its status.
struct Fault {
  static constexpr std::size_t kNameSize = 96;
  static constexpr std::size_t kMessageSize = 320;

  ErrorCode code = ErrorCode::Internal;
  Time tick = kNever;                    ///< the tick it was reported at; kNever outside one
  std::array<char, kNameSize> entity{};  ///< empty for the framework's own (a stale schedule)
  std::array<char, kNameSize> signal{};  ///< the signal's short name; empty for a tick hook
  std::array<char, kMessageSize> message{};

  bool empty() const { return message[0] == '\0'; }
};

/// "signal E.S: MESSAGE", "entity E: MESSAGE" or "MESSAGE", truncated to `size`; returns `out`.
/// Allocates nothing.
const char* formatFault(const Fault& fault, char* out, std::size_t size) noexcept;
std::string faultText(const Fault& fault);

/// Receives the faults reported on the thread that installed it with a FaultScope.
class FaultSink {
 public:
  /// `entity` reported `fault` (its tick not yet stamped). Must not allocate or throw.
  virtual void onFault(Entity& entity, const Fault& fault) noexcept = 0;

 protected:
  ~FaultSink() = default;
};

/// Makes `sink` receive the faults reported on the calling thread while the scope lives. Scopes
/// nest: the innermost receives. Without a scope, an entity latches its fault itself.
class FaultScope {
 public:
  explicit FaultScope(FaultSink& sink) noexcept;
  ~FaultScope();
  FaultScope(const FaultScope&) = delete;
  FaultScope& operator=(const FaultScope&) = delete;

  /// The calling thread's innermost sink, or null.
  static FaultSink* current() noexcept;

 private:
  FaultSink* previous_;
};

/// Keeps the first fault reported, for code outside the loop that turns it into an exception.
class FirstFault final : public FaultSink {
 public:
  void onFault(Entity& entity, const Fault& fault) noexcept override;
  bool has() const { return has_; }
  const Fault& fault() const { return fault_; }
  /// Throws sot::Error with the fault's code and text, when one was reported.
  void rethrow() const;

 private:
  bool has_ = false;
  Fault fault_;
};

/// Runs `fn` and throws the first fault it reported as a sot::Error (a command that shares code
/// with the tick path, a read on request). What fn throws propagates.
template <class F>
auto throwingFaults(F&& fn) -> decltype(fn()) {
  FirstFault first;
  if constexpr (std::is_void_v<decltype(fn())>) {
    {
      const FaultScope scope(first);
      fn();
    }
    first.rethrow();
  } else {
    auto result = [&] {
      const FaultScope scope(first);
      return fn();
    }();
    first.rethrow();
    return result;
  }
}

}  // namespace sot
