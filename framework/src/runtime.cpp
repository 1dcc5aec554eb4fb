// The control side of the Runtime: construction, start and stop, batches, posting and waiting.
// What runs on the thread that owns the graph is in runtime_loop.cpp.
#include "sot/runtime.hpp"

#include <chrono>
#include <cmath>
#include <string>
#include <system_error>

#include "sot/error.hpp"

namespace sot {

const char* runStateName(RunState state) {
  switch (state) {
    case RunState::Stopped:
      return "stopped";
    case RunState::Running:
      return "running";
    case RunState::Paused:
      return "paused";
  }
  return "?";
}

/// Pause, resume, step, clearFault and replaceGraph: requests that act on the Runtime's own
/// state, applied by the thread that runs the graph like any other request.
class Runtime::ControlRequest final : public Request {
 public:
  enum class Op { Pause, Resume, Step, ClearFault, Replace, Reset };
  ControlRequest(Runtime& runtime, Op op) : runtime_(runtime), op_(op) {}
  void apply(Graph& graph) noexcept override;

  std::int64_t steps = 0;   ///< Step: how many
  std::int64_t target = 0;  ///< Step: the tick counter once they are computed
  bool ok = false;          ///< applied with an effect (a loop thread runs, in the right state)
  std::unique_ptr<Graph> graph;  ///< Replace: the new graph in, the old one out
  Handover handover;             ///< Replace: run on both graphs just before the swap
  std::string error;             ///< Reset: what the first entity's reset() threw
  ErrorCode errorCode = ErrorCode::Internal;

 private:
  void setState(RunState state) noexcept;
  void replace() noexcept;
  void reset(Graph& graph) noexcept;

  Runtime& runtime_;
  Op op_;
};

void Runtime::ControlRequest::setState(RunState state) noexcept {
  Runtime& rt = runtime_;
  ok = rt.driver_.load(std::memory_order_relaxed) == Driver::Thread;
  if (!ok || rt.state_ == state) return;
  rt.state_ = state;
  rt.stepsLeft_ = 0;
  rt.log_.log(LogLevel::Info, rt.tick_, "%s at tick %lld", runStateName(state),
              static_cast<long long>(rt.tick_));
}

void Runtime::ControlRequest::apply(Graph& current) noexcept {
  Runtime& rt = runtime_;
  switch (op_) {
    case Op::Pause:
      setState(RunState::Paused);
      break;
    case Op::Resume:
      setState(RunState::Running);
      break;
    case Op::Step:
      ok = rt.driver_.load(std::memory_order_relaxed) == Driver::Thread &&
           rt.state_ == RunState::Paused;
      if (ok) rt.stepsLeft_ += steps;
      target = rt.tick_ + rt.stepsLeft_;
      break;
    case Op::ClearFault:
      rt.clearFaultNow();
      ok = true;
      break;
    case Op::Replace:
      replace();
      break;
    case Op::Reset:
      reset(current);
      break;
  }
}

void Runtime::ControlRequest::replace() noexcept {
  Runtime& rt = runtime_;
  // The hand-over is the caller's code: a throw must not escape this noexcept request.
  try {
    if (handover) handover(*rt.graph_, *graph);
  } catch (...) {
    rt.log_.log(LogLevel::Warning, rt.tick_, "graph hand-over threw; state not carried over");
  }
  // A started loop goes on with the new graph: its entities stop and start as the loop would.
  const bool started = rt.driver_.load(std::memory_order_relaxed) != Driver::None;
  if (started) rt.lifecycle(false);
  std::unique_ptr<Graph> old = std::move(rt.graph_);
  rt.setGraph(std::move(graph));
  if (started) rt.lifecycle(true);
  // No watch may keep a pointer into `old`, which the caller destroys: look them all up
  // in the new graph now, and publish what they find there.
  rt.watchesStale_ = true;
  if (!rt.watches_.empty()) rt.publishWatches();
  rt.log_.log(LogLevel::Info, rt.tick_, "graph '%s' replaces '%s' at tick %lld",
              rt.graph_->name.c_str(), old->name.c_str(), static_cast<long long>(rt.tick_));
  graph = std::move(old);
  ok = true;
}

void Runtime::ControlRequest::reset(Graph& graph) noexcept {
  Runtime& rt = runtime_;
  ok = rt.state_ != RunState::Running;
  if (!ok) return;
  for (Entity* e : graph.pool.entities()) {
    try {
      e->reset();
    } catch (const std::exception& err) {
      if (!error.empty()) continue;
      const auto* sotError = dynamic_cast<const Error*>(&err);
      errorCode = sotError != nullptr ? sotError->code() : ErrorCode::Internal;
      try {
        error = "entity " + e->name() + ": reset: " + err.what();
      } catch (...) {
        error = "reset failed";
      }
    }
  }
  if (!rt.watches_.empty()) rt.publishWatches();
  rt.log_.log(LogLevel::Info, rt.tick_, "entities reset at tick %lld",
              static_cast<long long>(rt.tick_));
}

namespace {

void checkGraph(const Graph* graph, const char* what) {
  if (graph == nullptr) {
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": expected a graph, got null");
  }
  constexpr double kMaxPeriod = 3600.0;
  if (!(std::isfinite(graph->period) && graph->period > 0.0 && graph->period <= kMaxPeriod)) {
    throw Error(ErrorCode::InvalidArgument, std::string(what) + ": graph '" + graph->name +
                                                "': expected a period in (0, 3600] seconds, got " +
                                                std::to_string(graph->period));
  }
}

const RuntimeOptions& checkOptions(const RuntimeOptions& o) {
  auto fail = [](const std::string& what) {
    throw Error(ErrorCode::InvalidArgument, "Runtime options: " + what);
  };
  constexpr std::size_t kMaxCapacity = std::size_t{1} << 20;
  if (o.queueCapacity < 1 || o.queueCapacity > kMaxCapacity) {
    fail("queueCapacity: expected 1 to 2^20, got " + std::to_string(o.queueCapacity));
  }
  if (o.logCapacity < 1 || o.logCapacity > kMaxCapacity) {
    fail("logCapacity: expected 1 to 2^20, got " + std::to_string(o.logCapacity));
  }
  if (!(std::isfinite(o.pollSeconds) && o.pollSeconds >= 0.0 && o.pollSeconds <= 1.0)) {
    fail("pollSeconds: expected 0 to 1 s, got " + std::to_string(o.pollSeconds));
  }
  if (o.priority < 0 || o.priority > 99) {
    fail("priority: expected 0 (default policy) or 1 to 99, got " + std::to_string(o.priority));
  }
  return o;
}

}  // namespace

Runtime::Runtime(std::unique_ptr<Graph> graph, RuntimeOptions options)
    : options_(checkOptions(options)), log_(options_.logCapacity), queue_(options_.queueCapacity) {
  checkGraph(graph.get(), "Runtime");
  setGraph(std::move(graph));
  publish();
}

Runtime::~Runtime() {
  try {
    stop();
  } catch (const std::exception& e) {
    log_.log(LogLevel::Error, tick_, "stopping the loop thread failed: %s", e.what());
  }
}

bool Runtime::isOwner() const {
  return owner_.load(std::memory_order_relaxed) == std::this_thread::get_id();
}

void Runtime::start(bool paused) {
  if (isOwner())
    throw Error(ErrorCode::Busy,
                "Runtime::start: called from the thread that runs "
                "the graph (inside a request or afterTick)");
  std::lock_guard<std::mutex> lock(control_);
  const Driver driver = driver_.load(std::memory_order_relaxed);
  if (driver != Driver::None) {
    throw Error(ErrorCode::Busy, driver == Driver::Thread ? "Runtime::start: the loop already runs"
                                                          : "Runtime::start: a batch runs");
  }
  stopRequested_.store(false, std::memory_order_relaxed);
  state_ = paused ? RunState::Paused : RunState::Running;
  stepsLeft_ = 0;
  shadow_.boundary = 0;
  shadow_.boundaryNs = 0;
  driver_.store(Driver::Thread, std::memory_order_relaxed);
  publish();
  try {
    thread_ = std::thread([this] { loopMain(); });
  } catch (const std::system_error& e) {
    driver_.store(Driver::None, std::memory_order_relaxed);
    state_ = RunState::Stopped;
    publish();
    throw Error(ErrorCode::Internal,
                std::string("Runtime::start: cannot launch the loop thread: ") + e.what());
  }
}

void Runtime::stop() {
  if (isOwner()) {
    throw Error(ErrorCode::Busy,
                "Runtime::stop: called from the thread that runs the graph "
                "(inside a request or afterTick)");
  }
  std::lock_guard<std::mutex> lock(control_);
  if (driver_.load(std::memory_order_relaxed) != Driver::Thread) return;
  // Posters push while holding control_: everything queued is in the queue now, and the loop
  // applies it at its next boundary before it exits.
  stopRequested_.store(true, std::memory_order_release);
  thread_.join();
  driver_.store(Driver::None, std::memory_order_relaxed);
}

/// Makes the calling thread the one that runs the graph for the duration of a batch.
struct Runtime::BatchScope {
  Runtime& rt;

  explicit BatchScope(Runtime& runtime) : rt(runtime) {
    if (rt.isOwner()) {
      throw Error(ErrorCode::Busy,
                  "Runtime::runBatch: called from the thread that runs the "
                  "graph (inside a request or afterTick)");
    }
    std::lock_guard<std::mutex> lock(rt.control_);
    const Driver driver = rt.driver_.load(std::memory_order_relaxed);
    if (driver != Driver::None) {
      throw Error(ErrorCode::Busy, driver == Driver::Thread
                                       ? "Runtime::runBatch: the loop thread runs; stop() it first"
                                       : "Runtime::runBatch: another batch runs");
    }
    rt.driver_.store(Driver::Batch, std::memory_order_relaxed);
    rt.owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
    rt.state_ = RunState::Running;
    rt.lifecycle(true);
    rt.publish();
  }
  BatchScope(const BatchScope&) = delete;
  BatchScope& operator=(const BatchScope&) = delete;

  ~BatchScope() {
    std::lock_guard<std::mutex> lock(rt.control_);
    // Requests queued after the last tick: nobody can queue more while control_ is held.
    rt.drainRequests();
    rt.lifecycle(false);
    rt.state_ = RunState::Stopped;
    rt.publish();
    rt.owner_.store(std::thread::id(), std::memory_order_relaxed);
    rt.driver_.store(Driver::None, std::memory_order_relaxed);
  }
};

bool Runtime::runBatch(std::int64_t n,
                       const std::function<void(const Graph&, std::int64_t tick)>& afterTick) {
  if (n < 0) {
    throw Error(ErrorCode::InvalidArgument,
                "Runtime::runBatch: expected a number of ticks >= 0, got " + std::to_string(n));
  }
  BatchScope scope(*this);
  const bool wall = options_.batchTiming != BatchTiming::None;
  const bool cpu = options_.batchTiming == BatchTiming::WallAndCpu;
  bool clean = !faulted_;
  for (std::int64_t i = 0; i < n; ++i) {
    drainRequests();
    computeTick(wall, cpu);
    publish();
    clean = clean && !faulted_;
    if (afterTick) afterTick(*graph_, tick_ - 1);
  }
  return clean;
}

bool Runtime::post(Request& request) {
  request.done_.store(false, std::memory_order_relaxed);
  // The thread that runs the graph is between two ticks whenever it can call post().
  if (isOwner()) {
    applyNow(request);
    return true;
  }
  std::lock_guard<std::mutex> lock(control_);
  if (driver_.load(std::memory_order_relaxed) == Driver::None) {
    owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
    applyNow(request);
    owner_.store(std::thread::id(), std::memory_order_relaxed);
    publish();
    return true;
  }
  if (queue_.push(&request)) return true;
  stats_.requestRejected();
  return false;
}

void Runtime::waitDone(const Request& request) const {
  const auto pause = std::chrono::duration<double>(options_.pollSeconds);
  while (!request.done()) std::this_thread::sleep_for(pause);
}

void Runtime::submit(Request& request, const char* what) {
  if (!post(request)) {
    throw Error(ErrorCode::Busy, std::string("Runtime::") + what + ": request queue full (" +
                                     std::to_string(queue_.capacity()) +
                                     " requests pending); the loop is behind or blocked, retry");
  }
  waitDone(request);
}

bool Runtime::pause() {
  ControlRequest request(*this, ControlRequest::Op::Pause);
  if (!post(request)) return false;
  waitDone(request);
  return request.ok;
}

bool Runtime::resume() {
  ControlRequest request(*this, ControlRequest::Op::Resume);
  if (!post(request)) return false;
  waitDone(request);
  return request.ok;
}

bool Runtime::clearFault() {
  ControlRequest request(*this, ControlRequest::Op::ClearFault);
  if (!post(request)) return false;
  waitDone(request);
  return true;
}

void Runtime::reset() {
  ControlRequest request(*this, ControlRequest::Op::Reset);
  submit(request, "reset");
  if (!request.ok) {
    throw Error(ErrorCode::Busy, "Runtime::reset: the loop is running: pause it first");
  }
  if (!request.error.empty()) throw Error(request.errorCode, request.error);
}

std::int64_t Runtime::step(std::int64_t n) {
  if (n < 1) {
    throw Error(ErrorCode::InvalidArgument,
                "Runtime::step: expected a number of ticks >= 1, got " + std::to_string(n));
  }
  if (isOwner()) {
    throw Error(ErrorCode::Busy,
                "Runtime::step: cannot wait for ticks on the thread that "
                "computes them (inside a request or afterTick)");
  }
  ControlRequest request(*this, ControlRequest::Op::Step);
  request.steps = n;
  submit(request, "step");
  if (!request.ok) {
    throw Error(ErrorCode::Busy, std::string("Runtime::step: the loop is not paused (state: ") +
                                     runStateName(status().state) + ")");
  }
  const auto pause = std::chrono::duration<double>(options_.pollSeconds);
  for (;;) {
    const RuntimeStatus s = status();
    if (s.tick >= request.target || s.state != RunState::Paused) return s.tick;
    std::this_thread::sleep_for(pause);
  }
}

std::unique_ptr<Graph> Runtime::replaceGraph(std::unique_ptr<Graph> graph, Handover handover) {
  checkGraph(graph.get(), "Runtime::replaceGraph");
  ControlRequest request(*this, ControlRequest::Op::Replace);
  request.graph = std::move(graph);
  request.handover = std::move(handover);
  submit(request, "replaceGraph");
  return std::move(request.graph);
}

RuntimeStatus Runtime::status() const { return published_.load(); }

rt::TickStatsSummary Runtime::stats() const { return stats_.summary(); }

}  // namespace sot
