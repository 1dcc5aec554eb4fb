#pragma once

#include <algorithm>
#include <array>
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <type_traits>
#include <utility>
#include <vector>

#include "sot/log.hpp"
#include "sot/pool.hpp"
#include "sot/rt/bounded_queue.hpp"
#include "sot/rt/tick_stats.hpp"
#include "sot/runtime_watch.hpp"
#include "sot/scheduler.hpp"

namespace sot {

/// What the control loop runs: the entities, their compiled schedule and the loop period.
/// Built (and compiled) before it is handed to a Runtime; after that only the thread that runs
/// the graph touches it (see docs/runtime.md).
struct Graph {
  Graph(std::string name, double period) : name(std::move(name)), period(period) {}
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  std::string name;
  double period;  ///< seconds, > 0; read when the graph is handed to the Runtime
  Pool pool;
  Scheduler scheduler{pool};
};

enum class RunState { Stopped, Running, Paused };
const char* runStateName(RunState state);

/// Work posted by another thread, applied by the loop between two ticks. apply() may allocate
/// (it is not part of a tick) but must not throw. The poster owns the request and must keep it
/// alive until done() is true.
class Request {
 public:
  virtual ~Request() = default;
  virtual void apply(Graph& graph) noexcept = 0;
  bool done() const { return done_.load(std::memory_order_acquire); }

 private:
  friend class Runtime;
  std::atomic<bool> done_{false};
};

/// Published by the loop at every tick boundary; read without blocking the loop.
struct RuntimeStatus {
  RunState state = RunState::Stopped;
  std::int64_t tick = 0;  ///< ticks computed so far; the next tick computed is this one
  double time = 0.0;      ///< tick * period, seconds
  double period = 0.0;
  bool faulted = false;
  /// Real time: index of the period boundary the loop waits for or serves (computed, paused
  /// and skipped periods all count, from 0 at start()), and its CLOCK_MONOTONIC time in ns.
  std::int64_t boundary = 0;
  std::int64_t boundaryNs = 0;
  std::uint64_t faults = 0;  ///< faults latched since construction: tells a new one apart
  Fault fault;               ///< the latched fault; empty() when not faulted
};

/// What runBatch() measures per tick. The wall clock costs two vDSO reads (about 20 ns each);
/// the thread CPU clock is a system call (about 0.2 us each on a VM). Real time measures both.
enum class BatchTiming { None, Wall, WallAndCpu };

struct RuntimeOptions {
  std::size_t queueCapacity = 256;  ///< rounded up to a power of two
  /// Minimum sleep between two polls when a poster waits for its request.
  double pollSeconds = 50e-6;
  std::size_t logCapacity = 1024;
  BatchTiming batchTiming = BatchTiming::Wall;
  /// SCHED_FIFO priority of the loop thread (1..99); 0 keeps the default policy. A refusal
  /// (no privilege) is logged as a warning and the loop runs anyway.
  int priority = 0;
};

namespace detail {

/// A seqlock over a trivially copyable T with a single writer. The payload is kept as atomic
/// words (release stores, acquire loads: plain moves on x86, and no fences, which
/// ThreadSanitizer does not model) so that a reader racing the writer sees torn words and
/// retries, instead of a data race. store() can write only a prefix of T when the rest did not
/// change.
template <class T>
class SeqLock {
  static_assert(std::is_trivially_copyable_v<T>, "SeqLock needs a trivially copyable type");
  static_assert(sizeof(T) % sizeof(std::uint64_t) == 0, "SeqLock needs whole words");
  static constexpr std::size_t kWords = sizeof(T) / sizeof(std::uint64_t);

 public:
  /// Writer only. Writes the first `bytes` bytes of `value` (rounded up to whole words); the
  /// rest keeps what an earlier store wrote.
  void store(const T& value, std::size_t bytes = sizeof(T)) noexcept {
    const std::size_t n = std::min((bytes + 7) / 8, kWords);
    const auto* src = reinterpret_cast<const unsigned char*>(&value);
    const std::uint64_t s = seq_.load(std::memory_order_relaxed);
    seq_.store(s + 1, std::memory_order_relaxed);
    // Release words: a reader that sees one of them also sees the odd sequence number.
    for (std::size_t i = 0; i < n; ++i) {
      std::uint64_t w;
      std::memcpy(&w, src + i * sizeof(w), sizeof(w));
      words_[i].store(w, std::memory_order_release);
    }
    seq_.store(s + 2, std::memory_order_release);
  }

  /// Any thread; retries while a store is in progress.
  T load() const noexcept {
    std::array<std::uint64_t, kWords> buf;
    for (unsigned attempt = 0;; ++attempt) {
      const std::uint64_t before = seq_.load(std::memory_order_acquire);
      for (std::size_t i = 0; i < kWords; ++i) buf[i] = words_[i].load(std::memory_order_acquire);
      if ((before & 1u) == 0 && seq_.load(std::memory_order_relaxed) == before) break;
      // The writer was preempted in the middle of a store: let it finish.
      if (attempt > 64) std::this_thread::yield();
    }
    T value;
    std::memcpy(static_cast<void*>(&value), buf.data(), sizeof(T));
    return value;
  }

 private:
  std::atomic<std::uint64_t> seq_{0};
  std::array<std::atomic<std::uint64_t>, kWords> words_{};
};

/// What execute() keeps of fn's result: nothing, a pointer or the value.
template <class R>
struct ResultSlot {
  std::optional<R> value;
  template <class F, class G>
  void call(F& fn, G& graph) {
    value.emplace(fn(graph));
  }
  R take() { return std::move(*value); }
};
template <class R>
struct ResultSlot<R&> {
  R* value = nullptr;
  template <class F, class G>
  void call(F& fn, G& graph) {
    value = &fn(graph);
  }
  R& take() { return *value; }
};
template <>
struct ResultSlot<void> {
  template <class F, class G>
  void call(F& fn, G& graph) {
    fn(graph);
  }
  void take() {}
};

template <class F, class R>
class CallRequest final : public Request {
 public:
  explicit CallRequest(F& fn) : fn_(fn) {}
  void apply(Graph& graph) noexcept override {
    try {
      slot_.call(fn_, graph);
    } catch (...) {
      error_ = std::current_exception();
    }
  }
  R take() {
    if (error_) std::rethrow_exception(error_);
    return slot_.take();
  }

 private:
  F& fn_;
  ResultSlot<R> slot_;
  std::exception_ptr error_;
};

}  // namespace detail

/// Runs a Graph tick by tick. Three modes:
/// - real time: start() launches the loop thread, which ticks at the graph period against the
///   monotonic clock; an overrun skips ahead to the next period boundary (no catch-up burst)
///   and is counted. The tick counter advances by one per computed tick, so the simulated time
///   tick * period stays deterministic and lags the wall clock after skips and pauses;
/// - paused: the loop thread keeps serving requests once per period but computes no tick;
///   step(n) computes n ticks;
/// - batch: runBatch() ticks on the calling thread as fast as possible, no wall clock; the same
///   graph and inputs give bit-identical results.
/// Requests from other threads go through a bounded lock-free queue and are applied between
/// ticks; a full queue rejects the request. With no loop thread and no batch running, requests
/// run at once on the caller's thread. A tick allocates nothing, takes no lock and throws
/// nothing. A fault that an entity reports is latched (status, log) until clearFault(); the
/// clock goes on meanwhile (ticks and time advance) but no signal is computed: every periodic
/// entity runs its safe action (Entity::safeTick) instead of its tick, so a device holds.
/// Entities see onStart() when the loop thread or a batch starts and onStop() when it ends.
///
/// Other threads read signal values from watches (watch()): snapshots published after every
/// computed tick, read without touching the graph or waiting for the loop.
///
/// Called from the thread that runs the graph (inside a request or afterTick), post(),
/// execute(), replaceGraph(), watch(), unwatch() and clearFault() apply at once: that thread is
/// between two ticks.
/// Never call the Runtime from inside a tick (a component's callback or tick hook), except
/// status(), stats() and log().
class Runtime {
 public:
  /// Throws sot::Error (InvalidArgument) on a null graph, a period that is not a positive
  /// finite number, or invalid options.
  explicit Runtime(std::unique_ptr<Graph> graph, RuntimeOptions options = {});
  Runtime(const Runtime&) = delete;
  Runtime& operator=(const Runtime&) = delete;
  /// Stops the loop thread if running.
  ~Runtime();

  /// Launches the loop thread (real-time mode), running or paused. Throws sot::Error (Busy) if
  /// it already runs or a batch runs.
  void start(bool paused = false);
  /// Stops and joins the loop thread, within about one period; pending requests are applied
  /// first. Does nothing when no loop thread runs.
  void stop();

  /// Pause / resume the loop thread at the next tick boundary and wait for it (at most about
  /// one period). False when the queue was full or no loop thread runs.
  bool pause();
  bool resume();
  /// Paused only: computes the next n ticks, one per period from the next boundary on, and
  /// waits for them (or for resume() or stop()). Returns the tick counter after them.
  /// Throws sot::Error: InvalidArgument when n < 1, Busy when not paused or the queue is full.
  std::int64_t step(std::int64_t n);

  /// Batch mode: computes n ticks on the calling thread, applying pending requests before each
  /// tick, calling `afterTick(graph, tick)` after each. Returns false if a fault was latched at
  /// any of them (the n ticks are computed all the same, safe actions while it is latched).
  /// Throws sot::Error (Busy) if the loop thread or another batch runs; InvalidArgument when
  /// n < 0. What afterTick throws propagates, the ticks before it stay computed.
  bool runBatch(std::int64_t n,
                const std::function<void(const Graph&, std::int64_t tick)>& afterTick = nullptr);

  /// Hands a request to the loop. False (request untouched) when the queue is full. When
  /// neither the loop thread nor a batch runs, or when called from the thread that runs the
  /// graph, the request is applied at once on the calling thread.
  bool post(Request& request);
  /// Posts `fn(graph)` and waits until the loop applied it; returns its result. Throws
  /// sot::Error (Busy, "request queue full") when rejected; rethrows what fn throws.
  template <class F>
  auto execute(F&& fn) -> decltype(fn(std::declval<Graph&>()));

  /// Swaps in a new graph between two ticks (atomically for every observer); the old graph is
  /// returned to the caller for destruction outside the loop. The tick counter carries on, the
  /// new period applies at once (the next boundary is one new period after the swap), and a
  /// latched fault is cleared with the graph that raised it. Throws sot::Error: InvalidArgument
  /// on a null graph or a bad period, Busy when the queue is full (the new graph is then
  /// destroyed). `handover(old, fresh)`, when given, runs in the same boundary just before the
  /// swap (to carry state over); it must not throw.
  using Handover = std::function<void(const Graph& old, Graph& fresh)>;
  std::unique_ptr<Graph> replaceGraph(std::unique_ptr<Graph> graph, Handover handover = nullptr);

  /// Watches "entity.signal" paths of the current graph (a request): after every computed tick,
  /// the thread that runs the graph copies their values into the watch, allocating nothing
  /// while their types and sizes stay; it also publishes them once before watch() returns, so
  /// read() never comes back empty. After a request or a replaced graph, every path is looked
  /// up again by name; one that no longer resolves reads as missing. Throws sot::Error naming
  /// the path (NotFound; InvalidArgument when not "entity.signal"), Busy when the queue is full.
  /// A handle dropped without unwatch() stops being published and is removed by the next
  /// watch() or unwatch().
  std::shared_ptr<const SignalWatch> watch(const std::vector<std::string>& signals);
  /// Stops publishing into `watch`, which keeps its last snapshot. False when it was not
  /// watched. Throws sot::Error (Busy) when the queue is full.
  bool unwatch(const std::shared_ptr<const SignalWatch>& watch);

  RuntimeStatus status() const;
  rt::TickStatsSummary stats() const;
  /// Log records written by the loop (faults, overruns, state changes).
  Logger& log() { return log_; }
  /// Clears a latched fault at the next boundary (the scheduler's too) and waits for it. False
  /// when the queue was full.
  bool clearFault();
  /// Not while running (paused, or no loop): calls reset() on every entity, in pool order, at
  /// the next boundary, and republishes the watches. The tick counter and time go on. Throws
  /// sot::Error: Busy when running or the queue is full, or what the first entity's reset()
  /// threw (naming it; the others are reset all the same).
  void reset();

 private:
  enum class Driver { None, Thread, Batch };
  class ControlRequest;
  struct BatchScope;

  void waitDone(const Request& request) const;
  void submit(Request& request, const char* what);
  bool isOwner() const;
  void applyNow(Request& request) noexcept;
  void setGraph(std::unique_ptr<Graph> graph) noexcept;

  // The thread that runs the graph (runtime_loop.cpp).
  void loopMain() noexcept;
  void drainRequests() noexcept;
  void computeTick(bool wall, bool cpu) noexcept;
  void latchFault(const Fault& fault) noexcept;
  void clearFaultNow() noexcept;
  /// onStart (true) or onStop (false) on every entity of the graph.
  void lifecycle(bool start) noexcept;
  void advanceBoundary() noexcept;
  void publish() noexcept;
  void setPriority() noexcept;
  // Watches (runtime_watch.cpp), on the thread that runs the graph.
  void publishWatches() noexcept;
  void pruneWatches();

  const RuntimeOptions options_;
  Logger log_;
  rt::BoundedQueue<Request*> queue_;
  rt::TickStats stats_;
  detail::SeqLock<RuntimeStatus> published_;

  // Control side: start, stop, batches and direct requests. The loop thread never takes it.
  std::mutex control_;
  std::thread thread_;
  std::atomic<Driver> driver_{Driver::None};
  std::atomic<std::thread::id> owner_{};
  std::atomic<bool> stopRequested_{false};

  // Owned by whichever thread runs the graph.
  std::unique_ptr<Graph> graph_;
  double period_ = 0.0;
  std::int64_t periodNs_ = 0;
  RunState state_ = RunState::Stopped;
  std::int64_t tick_ = 0;
  std::int64_t stepsLeft_ = 0;
  std::int64_t lastOverrunLog_ = -1;
  bool faulted_ = false;
  bool faultChanged_ = true;
  RuntimeStatus shadow_;
  std::vector<std::shared_ptr<SignalWatch>> watches_;
  /// The graph was replaced, or its pool changed (generation), since the watches last looked
  /// their signals up: look them up again by name before dereferencing any.
  bool watchesStale_ = false;
  std::uint64_t boundGeneration_ = 0;
  std::uint64_t boundSignalChanges_ = 0;
};

template <class F>
auto Runtime::execute(F&& fn) -> decltype(fn(std::declval<Graph&>())) {
  using R = decltype(fn(std::declval<Graph&>()));
  detail::CallRequest<std::remove_reference_t<F>, R> request(fn);
  submit(request, "execute");
  return request.take();
}

}  // namespace sot
