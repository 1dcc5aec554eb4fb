#pragma once

#include <array>
#include <atomic>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

#include "sot/value.hpp"

namespace sot {

class SignalBase;
struct Graph;

/// The values of a watch's signals at one tick boundary, all taken from the same tick.
struct SignalSnapshot {
  std::int64_t tick = -1;      ///< ticks computed when the values were taken (RuntimeStatus::tick)
  double time = 0.0;           ///< tick * period, seconds
  std::uint64_t sequence = 0;  ///< publications of the watch so far, this one included
  std::vector<Value> values;   ///< one per watched signal, in watch() order; None when missing
  std::vector<bool> present;   ///< false: the current graph has no such signal
};

/// Copies of some signals that the thread running the graph publishes after every computed tick
/// (see Runtime::watch), so that other threads read them without touching the graph and without
/// waiting for the loop. Triple buffered: the loop fills its back buffer in place and swaps it
/// with the middle one by one atomic exchange; a reader swaps the middle one for its front
/// buffer when it holds a newer snapshot. Neither side ever waits for the other, and a reader
/// always gets a whole snapshot.
///
/// Shared (std::shared_ptr) because the loop writes it while readers hold it, and a reader may
/// keep it after unwatch() or after the Runtime is gone: it then keeps its last snapshot.
class SignalWatch {
 public:
  SignalWatch(const SignalWatch&) = delete;
  SignalWatch& operator=(const SignalWatch&) = delete;

  /// The "entity.signal" paths, as given to Runtime::watch().
  const std::vector<std::string>& signals() const { return paths_; }

  /// Copies the latest snapshot into `out`; once `out` has the snapshot's types and sizes, this
  /// allocates nothing. Readers of the same watch take turns on a mutex that the loop never
  /// takes.
  void read(SignalSnapshot& out) const;
  SignalSnapshot read() const;

  /// The tick and sequence of the latest snapshot: poll them to tell whether read() has
  /// something new. The sequence also counts the publications that do not advance the tick (a
  /// replaced graph).
  std::int64_t latestTick() const { return latestTick_.load(std::memory_order_acquire); }
  std::uint64_t latestSequence() const { return latestSequence_.load(std::memory_order_acquire); }

  /// Copies the loop could not make in place, each of which may have allocated or freed on the
  /// loop thread: a watched signal changed type or size, appeared or vanished. 0 in steady
  /// state.
  std::uint64_t reallocations() const { return reallocations_.load(std::memory_order_relaxed); }

 private:
  friend class Runtime;
  struct Target {
    std::string entity;
    std::string signal;
  };
  static constexpr unsigned kIndex = 3u;
  static constexpr unsigned kFresh = 4u;

  explicit SignalWatch(std::vector<std::string> paths);
  static std::vector<Target> split(const std::vector<std::string>& paths);

  // The thread that runs the graph (runtime_watch.cpp).
  void resolve(const Graph& graph);
  void rebind(const Graph& graph) noexcept;
  void publish(std::int64_t tick, double time) noexcept;

  const std::vector<std::string> paths_;
  const std::vector<Target> targets_;

  // Written by the thread that runs the graph only.
  std::vector<const SignalBase*> bound_;  ///< nullptr: missing from the current graph
  unsigned back_ = 0;
  std::uint64_t published_ = 0;

  std::array<SignalSnapshot, 3> buffers_;
  /// Buffer index, | kFresh while no reader took it. Readers exchange it too, hence mutable.
  mutable std::atomic<unsigned> middle_{1};
  mutable std::mutex readers_;
  mutable unsigned front_ = 2;  ///< readers only, under readers_
  std::atomic<std::int64_t> latestTick_{-1};
  std::atomic<std::uint64_t> latestSequence_{0};
  std::atomic<std::uint64_t> reallocations_{0};
};

}  // namespace sot
