// The real-time path allocates nothing: scheduler ticks, lazy reads, logging and the bounded
// queue, counted by the replaced allocation functions of alloc_counter.cpp. Suites are named
// rt_* so that `ctest -R rt_` selects them.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sot/log.hpp>
#include <sot/pool.hpp>
#include <sot/rt/bounded_queue.hpp>
#include <sot/scheduler.hpp>

#include "alloc_counter.hpp"
#include "feedback_controller.hpp"
#include "inverted_pendulum.hpp"
#include "pendulum_model.hpp"

namespace {

using sot::Input;
using sot::Output;
using sot::Time;
using sot::Vector;
using sot::test::AllocCount;
using sot::test::AllocWindow;

constexpr int kSize = 6;
constexpr double kPeriod = 1e-3;
constexpr Time kWarmUp = 5;
constexpr Time kTicks = 1000;

/// Keeps the compiler from eliding an allocation whose result is otherwise unused.
void escape(const void* p) { asm volatile("" : : "g"(p) : "memory"); }

void expectNoAllocation(const AllocCount& d, const char* what) {
  EXPECT_EQ(d.news, 0u) << what;
  EXPECT_EQ(d.deletes, 0u) << what;
  EXPECT_EQ(d.mallocs, 0u) << what;
  EXPECT_EQ(d.frees, 0u) << what;
}

// ---------------------------------------------------------------------------------------------
// A 100-entity graph with a diamond:
//   ramp (every tick: t + i) -> 45 x (+1) -> join.a
//   ramp                     -> 45 x (+2) -> join.b
//   bias (constant output: 10 i)          -> join.c
//   join (a + b + c) -> scale (x 0.5) -> acc (periodic: its tick hook adds its input to its
//   stored state in place) -> 5 x (+1) -> sink
// so that, i being the coefficient index,
//   scale_t = t + 67.5 + 6 i, acc after ticks 0..n-1 = n (n - 1) / 2 + n (67.5 + 6 i), and the
//   sink at tick t reads acc as of tick t - 1 (tick hooks run after the signals).

class Ramp : public sot::Entity {
 public:
  explicit Ramp(const std::string& name) : Entity(name) {}
  Output<Vector> out_{this,
                      "out",
                      [](Vector& y, Time t) {
                        y.resize(kSize);
                        for (int i = 0; i < kSize; ++i) y(i) = static_cast<double>(t + i);
                      },
                      {},
                      sot::Recompute::EveryTick};
};

class Offset : public sot::Entity {
 public:
  Offset(const std::string& name, double offset) : Entity(name) {
    offset_.setConstant(Vector::Constant(kSize, offset));
  }
  Input<Vector> in_{this, "in"};
  Input<Vector> offset_{this, "offset"};
  Output<Vector> out_{
      this, "out", [this](Vector& y, Time t) { y = in_(t) + offset_(t); }, {&in_, &offset_}};
};

class Bias : public sot::Entity {
 public:
  explicit Bias(const std::string& name) : Entity(name) {
    out_.setConstant(Vector::LinSpaced(kSize, 0.0, 10.0 * (kSize - 1)));
  }
  Output<Vector> out_{this, "out"};
};

class Join : public sot::Entity {
 public:
  explicit Join(const std::string& name) : Entity(name) {}
  Input<Vector> a_{this, "a"};
  Input<Vector> b_{this, "b"};
  Input<Vector> c_{this, "c"};
  Output<Vector> out_{
      this, "out", [this](Vector& y, Time t) { y = a_(t) + b_(t) + c_(t); }, {&a_, &b_, &c_}};
};

class Scale : public sot::Entity {
 public:
  explicit Scale(const std::string& name) : Entity(name) {}
  Input<Vector> in_{this, "in"};
  Input<double> gain_{this, "gain", 0.5};
  Output<Vector> out_{
      this, "out", [this](Vector& y, Time t) { y = gain_(t) * in_(t); }, {&in_, &gain_}};
};

class Accumulator : public sot::Entity {
 public:
  explicit Accumulator(const std::string& name) : Entity(name) {
    state_.write(Vector::Zero(kSize), sot::kNever);
    setPeriodic(true);
    evaluateEachTick(in_);
  }
  void tick(const sot::TickContext& ctx) override {
    state_.mutableValue() += in_(ctx.time);
    state_.commit(ctx.time);
  }
  Input<Vector> in_{this, "in"};
  Output<Vector> state_{this, "state"};
};

struct TestGraph {
  static constexpr int kBranch = 45;
  static constexpr int kTail = 5;

  sot::Pool pool;
  sot::Scheduler scheduler{pool};
  Ramp* ramp = nullptr;
  Scale* scale = nullptr;
  Accumulator* acc = nullptr;
  Offset* sink = nullptr;

  TestGraph() {
    ramp = &add<Ramp>("ramp");
    Output<Vector>& a = chain("a", ramp->out_, kBranch, 1.0);
    Output<Vector>& b = chain("b", ramp->out_, kBranch, 2.0);
    auto& bias = add<Bias>("bias");
    auto& join = add<Join>("join");
    join.a_.plug(a);
    join.b_.plug(b);
    join.c_.plug(bias.out_);
    scale = &add<Scale>("scale");
    scale->in_.plug(join.out_);
    acc = &add<Accumulator>("acc");
    acc->in_.plug(scale->out_);
    chain("tail", acc->state_, kTail, 1.0);
    scheduler.addSignal(sink->out_);
    scheduler.compile();
  }

  template <class E, class... Args>
  E& add(const std::string& name, Args... args) {
    return static_cast<E&>(pool.add(std::make_unique<E>(name, args...)));
  }

  Output<Vector>& chain(const std::string& prefix, Output<Vector>& from, int n, double offset) {
    Output<Vector>* prev = &from;
    for (int k = 0; k < n; ++k) {
      sink = &add<Offset>(prefix + std::to_string(k), offset);
      sink->in_.plug(*prev);
      prev = &sink->out_;
    }
    return *prev;
  }

  static double scaleAt(Time t, int i) { return static_cast<double>(t) + 67.5 + 6.0 * i; }
  /// The accumulator after ticks 0 .. n - 1.
  static double accAfter(Time n, int i) {
    const double m = static_cast<double>(n);
    return m * (m - 1.0) / 2.0 + m * (67.5 + 6.0 * i);
  }
};

/// Checks the graph after ticks 0 .. last.
void expectGraphValues(const TestGraph& g, Time last) {
  ASSERT_EQ(g.scale->out_.value().size(), kSize);
  ASSERT_EQ(g.acc->state_.value().size(), kSize);
  ASSERT_EQ(g.sink->out_.value().size(), kSize);
  for (int i = 0; i < kSize; ++i) {
    EXPECT_DOUBLE_EQ(g.scale->out_.value()(i), TestGraph::scaleAt(last, i)) << "i = " << i;
    EXPECT_DOUBLE_EQ(g.acc->state_.value()(i), TestGraph::accAfter(last + 1, i)) << "i = " << i;
    EXPECT_DOUBLE_EQ(g.sink->out_.value()(i), TestGraph::accAfter(last, i) + TestGraph::kTail)
        << "i = " << i;
  }
}

TEST(rt_alloc, CounterSeesOperatorNew) {
  AllocWindow window;
  std::vector<int> v;
  v.push_back(1);
  escape(v.data());
  EXPECT_GE(window.delta().news, 1u);
}

TEST(rt_alloc, CounterSeesEigenMalloc) {
  if (!sot::test::mallocCounted()) GTEST_SKIP() << "malloc is owned by the sanitizer";
  AllocWindow window;
  Vector v = Vector::Zero(100);
  escape(v.data());
  EXPECT_GE(window.delta().mallocs, 1u);
}

TEST(rt_alloc, SchedulerTickOfA100EntityGraphAllocatesNothing) {
  TestGraph g;
  ASSERT_EQ(g.pool.size(), 100u);
  for (Time t = 0; t < kWarmUp; ++t)
    ASSERT_TRUE(g.scheduler.tick(t, kPeriod)) << g.scheduler.fault();
  bool ok = true;
  AllocWindow window;
  for (Time t = kWarmUp; t < kWarmUp + kTicks; ++t) ok = g.scheduler.tick(t, kPeriod) && ok;
  const AllocCount d = window.delta();
  ASSERT_TRUE(ok) << g.scheduler.fault();
  expectNoAllocation(d, "1000 scheduler ticks");
  expectGraphValues(g, kWarmUp + kTicks - 1);
}

TEST(rt_alloc, LazyReadsOfA100EntityGraphAllocateNothing) {
  TestGraph g;
  // Without the scheduler: read the sinks, then run the periodic hook as a device loop would.
  auto step = [&g](Time t) {
    escape(g.sink->out_(t).data());
    escape(g.scale->out_(t).data());
    g.acc->tick({t, kPeriod});
  };
  for (Time t = 0; t < kWarmUp; ++t) step(t);
  AllocWindow window;
  for (Time t = kWarmUp; t < kWarmUp + kTicks; ++t) step(t);
  const AllocCount d = window.delta();
  expectNoAllocation(d, "1000 ticks of lazy reads");
  expectGraphValues(g, kWarmUp + kTicks - 1);
}

TEST(rt_alloc, TutorialClosedLoopAllocatesNothing) {
  constexpr int kPairs = 10;
  const sot::tutorial::PendulumParameters params;
  const Eigen::RowVector4d gain = sot::tutorial::placePoles(
      sot::tutorial::pendulumLinearisation(params), Eigen::Vector4d(-2.0, -2.5, -3.0, -3.5));
  sot::Pool pool;
  std::vector<sot::Entity*> pendulums;
  std::vector<sot::tutorial::State> expected;
  std::vector<sot::tutorial::State> initial;
  for (int i = 0; i < kPairs; ++i) {
    const std::string id = std::to_string(i);
    pendulums.push_back(&pool.add(std::make_unique<sot::tutorial::InvertedPendulum>("ip" + id)));
    sot::Entity& k = pool.add(std::make_unique<sot::tutorial::FeedbackController>("k" + id));
    pool.plug("ip" + id + ".state", "k" + id + ".state");
    pool.plug("k" + id + ".force", "ip" + id + ".force");
    k.signal("gain").setValue(sot::Value(Vector(gain.transpose())));
    sot::tutorial::State s(0.0, 0.01 * (i + 1), 0.0, 0.0);
    pendulums.back()->signal("state").setValue(sot::Value(Vector(s)));
    expected.push_back(s);
    initial.push_back(s);
  }
  sot::Scheduler scheduler(pool);
  scheduler.compile();
  for (Time t = 0; t < kWarmUp; ++t) ASSERT_TRUE(scheduler.tick(t, kPeriod)) << scheduler.fault();
  bool ok = true;
  AllocWindow window;
  for (Time t = kWarmUp; t < kWarmUp + kTicks; ++t) ok = scheduler.tick(t, kPeriod) && ok;
  const AllocCount d = window.delta();
  ASSERT_TRUE(ok) << scheduler.fault();
  expectNoAllocation(d, "1000 ticks of the tutorial loop");
  // Each tick: the controller reads the state of the previous tick, the pendulum integrates.
  for (auto& s : expected) {
    for (Time t = 0; t < kWarmUp + kTicks; ++t) {
      s = sot::tutorial::pendulumStep(params, s, -gain.dot(s), kPeriod);
    }
  }
  for (int i = 0; i < kPairs; ++i) {
    const Vector got = pendulums[i]->signal("state").peek().asVector();
    ASSERT_EQ(got.size(), 4);
    EXPECT_LT((got - Vector(expected[i])).cwiseAbs().maxCoeff(), 1e-12) << "pendulum " << i;
    EXPECT_LT(std::abs(got(1)), 0.5 * initial[i](1)) << "pendulum " << i << " is not balancing";
  }
}

// ---------------------------------------------------------------------------------------------
// Logger.

std::vector<sot::LogRecord> drainAll(sot::Logger& logger) {
  std::vector<sot::LogRecord> out;
  logger.drain([&out](const sot::LogRecord& r) { out.push_back(r); });
  return out;
}

TEST(rt_log, FormattedLogAllocatesNothing) {
  sot::Logger logger(64);
  bool ok = true;
  AllocWindow window;
  for (int i = 0; i < 32; ++i) {
    ok = logger.log(sot::LogLevel::Warning, i, "tick %d: joint %s at %.3f rad, error %e", i,
                    "elbow", 0.5 * i, 1e-3 * i) &&
         ok;
  }
  const bool filtered = logger.log(sot::LogLevel::Debug, 99, "below the level: %d", 1);
  const AllocCount d = window.delta();
  EXPECT_TRUE(ok);
  EXPECT_FALSE(filtered);
  expectNoAllocation(d, "32 formatted log records");
  const auto records = drainAll(logger);
  ASSERT_EQ(records.size(), 32u);
  EXPECT_EQ(records[3].level, sot::LogLevel::Warning);
  EXPECT_EQ(records[3].tick, 3);
  EXPECT_STREQ(records[3].text, "tick 3: joint elbow at 1.500 rad, error 3.000000e-03");
  EXPECT_EQ(logger.dropped(), 0u);
}

TEST(rt_log, FullLoggerDropsAndCountsWithoutBlocking) {
  constexpr int kCapacity = 8;
  constexpr int kExtra = 10000;
  sot::Logger logger(kCapacity);
  int accepted = 0;
  int refused = 0;
  AllocWindow window;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < kCapacity + kExtra; ++i) {
    if (logger.log(sot::LogLevel::Error, i, "record %d", i)) {
      ++accepted;
    } else {
      ++refused;
    }
  }
  const auto elapsed = std::chrono::steady_clock::now() - start;
  const AllocCount d = window.delta();
  expectNoAllocation(d, "logging into a full ring");
  EXPECT_EQ(accepted, kCapacity);
  EXPECT_EQ(refused, kExtra);
  EXPECT_EQ(logger.dropped(), static_cast<std::uint64_t>(kExtra));
  // Generous: a blocking log would wait for a drain that never comes.
  EXPECT_LT(elapsed, std::chrono::seconds(1));
  const auto records = drainAll(logger);
  ASSERT_EQ(records.size(), static_cast<std::size_t>(kCapacity));
  EXPECT_STREQ(records.front().text, "record 0");
  EXPECT_STREQ(records.back().text, "record 7");
  EXPECT_TRUE(logger.log(sot::LogLevel::Error, 0, "room again"));
}

// ---------------------------------------------------------------------------------------------
// Bounded queue.

TEST(rt_queue, PushPopAllocateNothing) {
  sot::rt::BoundedQueue<std::int64_t> queue(1000);
  ASSERT_EQ(queue.capacity(), 1024u);
  const auto n = static_cast<std::int64_t>(queue.capacity());
  bool pushed = true;
  bool popped = true;
  bool fifo = true;
  AllocWindow window;
  for (std::int64_t i = 0; i < n; ++i) pushed = queue.push(i) && pushed;
  const bool overfull = queue.push(-1);
  for (std::int64_t i = 0; i < n; ++i) {
    std::int64_t v = -1;
    popped = queue.pop(v) && popped;
    fifo = fifo && v == i;
  }
  std::int64_t v = -1;
  const bool underflow = queue.pop(v);
  const AllocCount d = window.delta();
  expectNoAllocation(d, "push and pop");
  EXPECT_TRUE(pushed);
  EXPECT_FALSE(overfull);
  EXPECT_TRUE(popped);
  EXPECT_TRUE(fifo);
  EXPECT_FALSE(underflow);
}

TEST(rt_queue, TwoProducersOneConsumerDeliverEachItemOnce) {
  constexpr int kProducers = 2;
  constexpr std::int64_t kPerProducer = 50000;
  constexpr std::int64_t kItems = kProducers * kPerProducer;
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  // Small, so that the producers often find it full and the consumer empty.
  sot::rt::BoundedQueue<std::int64_t> queue(64);
  std::atomic<bool> go{false};
  std::atomic<bool> stop{false};
  std::atomic<int> ready{0};
  std::vector<std::thread> producers;
  for (int p = 0; p < kProducers; ++p) {
    producers.emplace_back([&, p] {
      ready.fetch_add(1);
      while (!go.load()) std::this_thread::yield();
      for (std::int64_t k = 0; k < kPerProducer && !stop.load(std::memory_order_relaxed);) {
        if (queue.push(p * kPerProducer + k)) {
          ++k;
        } else {
          std::this_thread::yield();
        }
      }
      // Thread exit frees the thread's state: keep it out of the counted window.
      while (!stop.load()) std::this_thread::yield();
    });
  }
  std::vector<int> seen(kItems, 0);
  std::vector<std::int64_t> lastOf(kProducers, -1);
  std::int64_t received = 0;
  std::int64_t outOfOrder = 0;
  std::int64_t outOfRange = 0;
  bool timedOut = false;
  while (ready.load() < kProducers) std::this_thread::yield();
  AllocWindow window;
  go.store(true);
  while (received < kItems) {
    std::int64_t v = -1;
    if (!queue.pop(v)) {
      if (std::chrono::steady_clock::now() > deadline) {
        timedOut = true;
        break;
      }
      std::this_thread::yield();
      continue;
    }
    ++received;
    if (v < 0 || v >= kItems) {
      ++outOfRange;
      continue;
    }
    ++seen[v];
    const auto p = static_cast<std::size_t>(v / kPerProducer);
    if (v <= lastOf[p]) ++outOfOrder;
    lastOf[p] = v;
  }
  const AllocCount d = window.delta();
  stop.store(true);
  for (auto& t : producers) t.join();
  ASSERT_FALSE(timedOut) << "received " << received << " of " << kItems;
  EXPECT_EQ(received, kItems);
  EXPECT_EQ(outOfRange, 0);
  EXPECT_EQ(outOfOrder, 0) << "one producer's items must come out in its order";
  std::int64_t notOnce = 0;
  for (int count : seen) notOnce += count != 1 ? 1 : 0;
  EXPECT_EQ(notOnce, 0);
  std::int64_t extra = 0;
  EXPECT_FALSE(queue.pop(extra)) << "left over: " << extra;
  expectNoAllocation(d, "concurrent push and pop");
}

}  // namespace
