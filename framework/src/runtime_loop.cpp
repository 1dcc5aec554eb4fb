// What the thread that runs the graph does: the real-time loop, ticks, requests, the overrun
// policy and publishing the status. Nothing here allocates, locks, throws or does I/O once the
// loop runs (the logger formats into its preallocated ring).
#include <pthread.h>
#include <sched.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <ctime>

#include "sot/error.hpp"
#include "sot/runtime.hpp"

namespace sot {

namespace {

constexpr std::int64_t kNsPerSecond = 1'000'000'000;
/// At most one overrun record per this many boundaries, so that a graph too slow for its period
/// does not flood the log ring and crowd out the fault records.
constexpr std::int64_t kOverrunLogInterval = 1000;

std::int64_t nowNs(clockid_t clock) noexcept {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

std::uint64_t elapsed(std::int64_t from, std::int64_t to) noexcept {
  return to > from ? static_cast<std::uint64_t>(to - from) : 0;
}

void sleepUntil(std::int64_t ns) noexcept {
  timespec ts{};
  ts.tv_sec = static_cast<time_t>(ns / kNsPerSecond);
  ts.tv_nsec = static_cast<long>(ns % kNsPerSecond);
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) == EINTR) {
  }
}

}  // namespace

void Runtime::setGraph(std::unique_ptr<Graph> graph) noexcept {
  graph_ = std::move(graph);
  period_ = graph_->period;
  periodNs_ = std::max<std::int64_t>(1, std::llround(period_ * static_cast<double>(kNsPerSecond)));
  clearFaultNow();
}

void Runtime::applyNow(Request& request) noexcept {
  request.apply(*graph_);
  // A command that changed the graph (a task's add, the solver's push plug through the pool)
  // leaves the schedule stale: it is rebuilt here, between two ticks. That allocates, as the
  // change itself did; a graph that no longer compiles faults at the next tick.
  if (graph_->scheduler.stale()) {
    try {
      graph_->scheduler.compile();
    } catch (const std::exception& e) {
      log_.log(LogLevel::Error, tick_, "the graph changed and does not compile: %s", e.what());
    }
  }
  stats_.requestApplied();
  // The poster may destroy the request as soon as it sees done: touch it no more.
  request.done_.store(true, std::memory_order_release);
}

void Runtime::drainRequests() noexcept {
  // Bounded, so that a flood of requests cannot hold the loop at one boundary forever.
  Request* request = nullptr;
  for (std::size_t i = 0, n = queue_.capacity(); i < n && queue_.pop(request); ++i) {
    applyNow(*request);
  }
}

void Runtime::computeTick(bool wall, bool cpu) noexcept {
  // CPU time is read inside the wall-time interval: per tick, cpu <= wall.
  const std::int64_t w0 = wall ? nowNs(CLOCK_MONOTONIC) : 0;
  const std::int64_t c0 = cpu ? nowNs(CLOCK_THREAD_CPUTIME_ID) : 0;
  // While a fault is latched the clock goes on: the tick is the entities' safe actions.
  if (faulted_) {
    graph_->scheduler.safeTick(tick_, period_);
  } else if (!graph_->scheduler.tick(tick_, period_)) {
    latchFault(graph_->scheduler.lastFault());
  }
  const std::int64_t c1 = cpu ? nowNs(CLOCK_THREAD_CPUTIME_ID) : 0;
  const std::int64_t w1 = wall ? nowNs(CLOCK_MONOTONIC) : 0;
  if (cpu) stats_.recordCpu(elapsed(c0, c1));
  if (wall) stats_.recordWall(elapsed(w0, w1));
  ++tick_;
  stats_.tickComputed();
  if (stepsLeft_ > 0) --stepsLeft_;
  if (watches_.empty()) return;
  publishWatches();
  if (wall) stats_.recordPublish(elapsed(w1, nowNs(CLOCK_MONOTONIC)));
}

void Runtime::latchFault(const Fault& fault) noexcept {
  faulted_ = true;
  // Copied into the status's fixed buffer: nothing allocated.
  shadow_.fault = fault;
  if (shadow_.fault.empty()) std::snprintf(shadow_.fault.message.data(), 8, "fault");
  ++shadow_.faults;
  faultChanged_ = true;
  std::array<char, 2 * Fault::kNameSize + Fault::kMessageSize + 16> text{};
  log_.log(LogLevel::Error, tick_,
           "fault at tick %lld, safe actions until clearFault() (the clock goes on): %s",
           static_cast<long long>(tick_), formatFault(shadow_.fault, text.data(), text.size()));
}

void Runtime::clearFaultNow() noexcept {
  graph_->scheduler.clearFault();
  if (faulted_) {
    log_.log(LogLevel::Info, tick_, "fault cleared at tick %lld", static_cast<long long>(tick_));
  }
  faulted_ = false;
  shadow_.fault = Fault();
  faultChanged_ = true;
}

void Runtime::lifecycle(bool start) noexcept {
  for (Entity* e : graph_->pool.entities()) {
    try {
      if (start) {
        e->onStart();
      } else {
        e->onStop();
      }
    } catch (const std::exception& err) {
      const auto* error = dynamic_cast<const Error*>(&err);
      log_.log(LogLevel::Error, tick_, "entity %s: %s threw: %s", e->name().c_str(),
               start ? "onStart" : "onStop", err.what());
      if (faulted_) continue;
      Fault f;
      f.code = error != nullptr ? error->code() : ErrorCode::Internal;
      f.tick = tick_;
      std::snprintf(f.entity.data(), f.entity.size(), "%s", e->name().c_str());
      std::snprintf(f.message.data(), f.message.size(), "%s: %s", start ? "onStart" : "onStop",
                    err.what());
      e->latchFault(f);
      latchFault(f);
    }
  }
}

void Runtime::advanceBoundary() noexcept {
  const std::int64_t deadline = shadow_.boundaryNs + periodNs_;
  const std::int64_t now = nowNs(CLOCK_MONOTONIC);
  std::int64_t advance = 1;
  if (now > deadline) {
    // The first boundary after now; those in between are skipped, not caught up.
    const std::int64_t skipped = (now - deadline) / periodNs_ + 1;
    stats_.overrun(static_cast<std::uint64_t>(skipped));
    advance += skipped;
    if (lastOverrunLog_ < 0 || shadow_.boundary - lastOverrunLog_ >= kOverrunLogInterval) {
      lastOverrunLog_ = shadow_.boundary;
      log_.log(LogLevel::Warning, tick_,
               "overrun at tick %lld: the period ended %lld us after its boundary, more than "
               "the %lld us period (wake-up latency included); %lld period(s) skipped (%llu "
               "overruns so far)",
               static_cast<long long>(tick_),
               static_cast<long long>((now - shadow_.boundaryNs) / 1000),
               static_cast<long long>(periodNs_ / 1000), static_cast<long long>(skipped),
               static_cast<unsigned long long>(stats_.overruns()));
    }
  }
  shadow_.boundary += advance;
  shadow_.boundaryNs += advance * periodNs_;
}

void Runtime::publish() noexcept {
  shadow_.state = state_;
  shadow_.tick = tick_;
  shadow_.time = static_cast<double>(tick_) * period_;
  shadow_.period = period_;
  shadow_.faulted = faulted_;
  // The fault text is most of the status and rarely changes: write it only when it did.
  published_.store(shadow_, faultChanged_ ? sizeof(RuntimeStatus) : offsetof(RuntimeStatus, fault));
  faultChanged_ = false;
}

void Runtime::setPriority() noexcept {
  if (options_.priority <= 0) return;
  sched_param param{};
  param.sched_priority = options_.priority;
  const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &param);
  if (err != 0) {
    log_.log(LogLevel::Warning, tick_,
             "cannot run the loop at SCHED_FIFO priority %d (%s); default policy kept",
             options_.priority, err == EPERM ? "not permitted" : "refused");
  }
}

void Runtime::loopMain() noexcept {
  owner_.store(std::this_thread::get_id(), std::memory_order_relaxed);
  setPriority();
  lastOverrunLog_ = -1;
  shadow_.boundary = 0;
  shadow_.boundaryNs = nowNs(CLOCK_MONOTONIC);
  lifecycle(true);
  publish();
  log_.log(LogLevel::Info, tick_, "loop started %s at tick %lld, period %lld us",
           runStateName(state_), static_cast<long long>(tick_),
           static_cast<long long>(periodNs_ / 1000));
  for (;;) {
    // Read before draining: whatever was queued before stop() is applied by this last drain.
    const bool stopping = stopRequested_.load(std::memory_order_acquire);
    drainRequests();
    if (stopping) break;
    if (state_ == RunState::Running || stepsLeft_ > 0) computeTick(true, true);
    advanceBoundary();
    publish();
    sleepUntil(shadow_.boundaryNs);
  }
  lifecycle(false);
  state_ = RunState::Stopped;
  stepsLeft_ = 0;
  publish();
  log_.log(LogLevel::Info, tick_, "loop stopped at tick %lld", static_cast<long long>(tick_));
  owner_.store(std::thread::id(), std::memory_order_relaxed);
}

}  // namespace sot
