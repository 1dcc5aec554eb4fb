// The runtime's tick path allocates nothing once started: the real-time loop of the tutorial
// pendulum, with and without watched signals, the requests and control calls served between its
// ticks, a graph swap, batch runs; snapshot reads and in-place value copies neither.
// alloc_counter.cpp counts every heap call of the process, so in each window the test's own
// thread does nothing that allocates either (it polls the status and sleeps).
#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <sot/runtime.hpp>

#include "alloc_counter.hpp"
#include "runtime_fixtures.hpp"

namespace sot::test {
namespace {

constexpr double kPeriod = 1e-3;
constexpr std::int64_t kWindowTicks = 200;

void expectNoAllocation(const AllocCount& d, const char* what) {
  EXPECT_EQ(d.news, 0u) << what;
  EXPECT_EQ(d.deletes, 0u) << what;
  EXPECT_EQ(d.mallocs, 0u) << what;
  EXPECT_EQ(d.frees, 0u) << what;
}

/// Starts the loop, warms it up, then counts the heap calls of the process over kWindowTicks
/// real-time ticks while this thread only polls and sleeps; stops the loop.
AllocCount countOverRealTimeTicks(Runtime& rt, bool& reached) {
  rt.start();
  reached = waitUntil([&] { return rt.status().tick >= 20; });
  const std::int64_t from = rt.status().tick;
  AllocWindow window;
  reached = reached && waitUntil([&] { return rt.status().tick >= from + kWindowTicks; });
  const AllocCount d = window.delta();
  rt.stop();
  return d;
}

TEST(rt_runtime_alloc, RealTimeLoopAllocatesNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  bool reached = false;
  const AllocCount d = countOverRealTimeTicks(rt, reached);
  ASSERT_TRUE(reached);
  expectNoAllocation(d, "200 real-time ticks");
  EXPECT_FALSE(rt.status().faulted);
}

TEST(rt_runtime_alloc, RealTimeLoopPublishingWatchesAllocatesNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const std::shared_ptr<const SignalWatch> robot = rt.watch({"IP.state", "K.force"});
  const std::shared_ptr<const SignalWatch> control = rt.watch({"K.state", "K.gain"});
  bool reached = false;
  const AllocCount d = countOverRealTimeTicks(rt, reached);
  ASSERT_TRUE(reached);
  expectNoAllocation(d, "200 real-time ticks publishing two watches");
  EXPECT_FALSE(rt.status().faulted);
  EXPECT_EQ(robot->latestTick(), rt.status().tick);
  EXPECT_EQ(control->latestTick(), rt.status().tick);
  EXPECT_EQ(robot->reallocations(), 0u);
  EXPECT_EQ(control->reallocations(), 0u);
}

TEST(rt_runtime_alloc, BatchRunsPublishingAWatchAllocateNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "K.force"});
  ASSERT_TRUE(rt.runBatch(10)) << "warm-up";
  bool ok = false;
  AllocWindow window;
  ok = rt.runBatch(kWindowTicks);
  const AllocCount d = window.delta();
  ASSERT_TRUE(ok);
  expectNoAllocation(d, "batch run publishing a watch");
  EXPECT_EQ(watch->latestTick(), 10 + kWindowTicks);
}

TEST(rt_runtime_alloc, SnapshotReadsIntoASizedSnapshotAllocateNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "K.force", "K.gain"});
  SignalSnapshot s;
  watch->read(s);  // sizes s
  ASSERT_TRUE(rt.runBatch(3));
  AllocWindow window;
  watch->read(s);
  const AllocCount d = window.delta();
  expectNoAllocation(d, "a snapshot read");
  EXPECT_EQ(s.tick, 3);
  EXPECT_EQ(s.values[2].asVector().size(), 4);
}

/// Whether `to.assignInPlace(from)` returned true, and whether it touched the heap.
template <class T>
std::pair<bool, bool> assignment(Value& to, const T& from) {
  AllocWindow window;
  const bool inPlace = to.assignInPlace(from);
  return {inPlace, window.delta().total() != 0};
}

TEST(rt_runtime_alloc, InPlaceAssignmentReusesStorageOfTheSameTypeAndSize) {
  using Result = std::pair<bool, bool>;
  const Result reused{true, false};
  const Vector four = Vector::Constant(4, 2.0);
  const Vector five = Vector::Constant(5, 3.0);
  Value v(Vector(Vector::Zero(4)));
  EXPECT_EQ(assignment(v, four), reused);
  EXPECT_EQ(v.asVector(), four);
  EXPECT_EQ(assignment(v, five).first, false) << "another size";
  EXPECT_EQ(v.asVector(), five);
  const Matrix m23 = Matrix::Constant(2, 3, 1.0);
  Value m(Matrix(Matrix::Zero(3, 2)));
  EXPECT_EQ(assignment(m, m23), reused) << "as many coefficients";
  EXPECT_EQ(m.asMatrix(), m23);
  const std::string shortText = "short";
  const std::string longText(100, 'x');
  Value text(std::string(50, 'y'));
  EXPECT_EQ(assignment(text, shortText), reused);
  EXPECT_EQ(assignment(text, longText), Result(false, true)) << "beyond the capacity";
  EXPECT_EQ(text.asString(), longText);
  const Value list(ValueList{Value(1.0), Value(Vector(Vector::Zero(3)))});
  Value copy(ValueList{Value(0.0), Value(Vector(Vector::Ones(3)))});
  EXPECT_EQ(assignment(copy, list), reused);
  EXPECT_EQ(copy, list);
  Value scalar(1.5);
  EXPECT_EQ(assignment(scalar, 2.5), reused);
  EXPECT_EQ(assignment(scalar, true), Result(false, false)) << "another type";
  EXPECT_TRUE(scalar.asBool());
  const Result freed = assignment(v, Value());
  EXPECT_FALSE(freed.first);
  EXPECT_EQ(freed.second, mallocCounted()) << "Eigen frees with std::free";
  EXPECT_TRUE(v.isNone());
  EXPECT_EQ(assignment(v, Value()), reused);
}

TEST(rt_runtime_alloc, RequestsAndControlBetweenTicksAllocateNothing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  std::unique_ptr<Graph> spare = makePendulumGraph(kPeriod, tilted(-0.1), "spare");
  const Graph* sparePtr = spare.get();
  rt.start();
  ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= 20; })) << "warm-up";
  double force = 0.0;
  std::int64_t stepped = 0;
  bool paused = false;
  bool resumed = false;
  bool cleared = false;
  std::unique_ptr<Graph> old;
  AllocWindow window;
  force = rt.execute([](Graph& g) { return g.pool.entity("K").signal("force").peek().asDouble(); });
  paused = rt.pause();
  stepped = rt.step(3);
  resumed = rt.resume();
  cleared = rt.clearFault();
  old = rt.replaceGraph(std::move(spare));
  const rt::TickStatsSummary stats = rt.stats();
  const AllocCount d = window.delta();
  rt.stop();
  expectNoAllocation(d, "execute, pause, step, resume, clearFault, replaceGraph, stats");
  EXPECT_NE(force, 0.0);
  EXPECT_TRUE(paused);
  EXPECT_GE(stepped, 23);
  EXPECT_TRUE(resumed);
  EXPECT_TRUE(cleared);
  EXPECT_GE(stats.requests, 6u);
  ASSERT_NE(old, nullptr);
  EXPECT_EQ(old->name, "pendulum");
  EXPECT_EQ(rt.execute([](Graph& g) { return &g; }), sparePtr);
}

TEST(rt_runtime_alloc, BatchRunsAllocateNothing) {
  for (BatchTiming timing : {BatchTiming::None, BatchTiming::Wall, BatchTiming::WallAndCpu}) {
    RuntimeOptions options;
    options.batchTiming = timing;
    Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)), options);
    double sum = 0.0;
    const std::function<void(const Graph&, std::int64_t)> afterTick =
        [&sum](const Graph&, std::int64_t t) { sum += static_cast<double>(t); };
    ASSERT_TRUE(rt.runBatch(10, afterTick)) << "warm-up";
    bool ok = false;
    AllocWindow window;
    ok = rt.runBatch(kWindowTicks, afterTick);
    ok = rt.runBatch(kWindowTicks) && ok;
    const AllocCount d = window.delta();
    ASSERT_TRUE(ok);
    expectNoAllocation(d, "batch runs");
    EXPECT_EQ(rt.status().tick, 10 + 2 * kWindowTicks);
    EXPECT_EQ(sum, static_cast<double>((10 + kWindowTicks) * (9 + kWindowTicks) / 2));
  }
}

}  // namespace
}  // namespace sot::test
