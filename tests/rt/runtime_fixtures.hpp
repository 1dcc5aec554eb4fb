// Graphs and test entities shared by the runtime tests and the runtime's allocation test.
#pragma once

#include <gtest/gtest.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sot/entity.hpp>
#include <sot/error.hpp>
#include <sot/factory.hpp>
#include <sot/plugin.hpp>
#include <sot/runtime.hpp>

#include "pendulum_model.hpp"

SOT_PLUGIN_DECLARE(tutorial);

namespace sot::test {

inline std::int64_t monotonicNs() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

/// Polls `done()` every millisecond until it holds or `seconds` passed. A template, not a
/// std::function, so that waiting allocates nothing inside an allocation-counting window.
template <class Pred>
bool waitUntil(Pred done, double seconds = 20.0) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

inline const Factory& tutorialFactory() {
  static const std::unique_ptr<Factory> factory = [] {
    auto f = std::make_unique<Factory>();
    registerPlugin(*f, "tutorial", &sot_plugin_register_tutorial);
    return f;
  }();
  return *factory;
}

inline Eigen::RowVector4d pendulumGain() {
  return tutorial::placePoles(tutorial::pendulumLinearisation(tutorial::PendulumParameters{}),
                              Eigen::Vector4d(-2.0, -2.5, -3.0, -3.5));
}

inline tutorial::State tilted(double theta) { return tutorial::State(0.0, theta, 0.0, 0.0); }

/// The tutorial's closed loop: IP.state -> K.state, K.force -> IP.force, compiled.
inline std::unique_ptr<Graph> makePendulumGraph(double period, const tutorial::State& initial,
                                                const std::string& name = "pendulum") {
  auto g = std::make_unique<Graph>(name, period);
  Entity& ip = g->pool.create(tutorialFactory(), "InvertedPendulum", "IP");
  Entity& k = g->pool.create(tutorialFactory(), "FeedbackController", "K");
  g->pool.plug("IP.state", "K.state");
  g->pool.plug("K.force", "IP.force");
  k.call("setGain", {Value(Vector(pendulumGain().transpose()))});
  ip.signal("state").setValue(Value(Vector(initial)));
  g->scheduler.compile();
  return g;
}

inline tutorial::State pendulumState(const Graph& g) {
  return g.pool.entity("IP").signal("state").peek().asVector();
}

/// The same loop by direct calls of the model: `ticks` steps of force = -K x, then RK4.
inline tutorial::State directPendulum(const tutorial::State& initial, std::int64_t ticks,
                                      double period) {
  const tutorial::PendulumParameters params;
  const Eigen::RowVector4d gain = pendulumGain();
  tutorial::State s = initial;
  for (std::int64_t t = 0; t < ticks; ++t) {
    s = tutorial::pendulumStep(params, s, -gain.dot(s), period);
  }
  return s;
}

/// What a SlowTicker saw of one tick.
struct TickRecord {
  Time t = 0;
  std::int64_t boundary = 0;    ///< the period boundary the loop served (from status())
  std::int64_t boundaryNs = 0;  ///< its time
  std::int64_t startNs = 0;
  std::int64_t endNs = 0;
};

/// A periodic entity whose tick hook busy-waits `slowNs` on chosen ticks and records, in a
/// preallocated buffer, when each tick ran and which boundary the runtime served.
class SlowTicker : public Entity {
 public:
  SlowTicker(const std::string& name, std::vector<Time> slowTicks, std::int64_t slowNs)
      : Entity(name), slowTicks_(std::move(slowTicks)), slowNs_(slowNs) {
    setPeriodic(true);
    records.reserve(kCapacity);
  }

  void tick(const TickContext& ctx) override {
    TickRecord r;
    r.t = ctx.time;
    r.startNs = monotonicNs();
    if (runtime != nullptr) {
      const RuntimeStatus s = runtime->status();
      r.boundary = s.boundary;
      r.boundaryNs = s.boundaryNs;
    }
    if (isSlow(ctx.time)) {
      while (monotonicNs() < r.startNs + slowNs_) {
      }
    }
    r.endNs = monotonicNs();
    if (records.size() < kCapacity) records.push_back(r);
  }

  bool isSlow(Time t) const {
    for (Time s : slowTicks_) {
      if (s == t) return true;
    }
    return false;
  }

  static constexpr std::size_t kCapacity = 100000;
  const Runtime* runtime = nullptr;
  std::vector<TickRecord> records;

 private:
  std::vector<Time> slowTicks_;
  std::int64_t slowNs_;
};

/// A periodic entity that takes some time per tick and checks that nothing changes `shared`
/// while its tick runs; requests from other threads increment `shared` and check `inTick`.
class Probe : public Entity {
 public:
  explicit Probe(const std::string& name, std::int64_t busyNs = 0) : Entity(name), busyNs_(busyNs) {
    setPeriodic(true);
  }

  void tick(const TickContext& ctx) override {
    inTick = true;
    const std::int64_t before = shared;
    const std::int64_t until = monotonicNs() + busyNs_;
    while (monotonicNs() < until) {
    }
    if (shared != before) ++torn;
    if (first == kNever) first = ctx.time;
    last = ctx.time;
    ++ticks;
    inTick = false;
  }

  bool inTick = false;
  std::int64_t shared = 0;
  std::int64_t torn = 0;
  std::int64_t ticks = 0;
  Time first = kNever;
  Time last = kNever;

 private:
  std::int64_t busyNs_;
};

/// Every record the runtime logged since the last drain.
inline std::vector<LogRecord> drainLog(Runtime& rt) {
  std::vector<LogRecord> out;
  rt.log().drain([&out](const LogRecord& r) { out.push_back(r); });
  return out;
}

inline bool logHas(const std::vector<LogRecord>& records, LogLevel level, const char* text) {
  for (const LogRecord& r : records) {
    if (r.level == level && std::strstr(r.text, text) != nullptr) return true;
  }
  return false;
}

/// The code of the sot::Error that f throws (a test failure when it throws none).
template <class F>
ErrorCode codeOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.code();
  }
  ADD_FAILURE() << "no sot::Error thrown";
  return ErrorCode::Internal;
}

/// The message of the sot::Error that f throws, or "no error".
template <class F>
std::string messageOf(F&& f) {
  try {
    f();
  } catch (const Error& e) {
    return e.what();
  }
  return "no error";
}

class NoopRequest : public Request {
 public:
  void apply(Graph&) noexcept override {}
};

/// Holds the loop inside apply() until opened.
class GateRequest : public Request {
 public:
  void apply(Graph&) noexcept override {
    entered.store(true);
    while (!open.load()) std::this_thread::sleep_for(std::chrono::microseconds(100));
  }
  std::atomic<bool> entered{false};
  std::atomic<bool> open{false};
};

template <class E, class... Args>
E& addEntity(Graph& g, Args&&... args) {
  return static_cast<E&>(g.pool.add(std::make_unique<E>(std::forward<Args>(args)...)));
}

}  // namespace sot::test
