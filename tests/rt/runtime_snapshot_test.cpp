// Published signal snapshots (Runtime::watch): every snapshot holds values of one tick, checked
// against direct calls of the pendulum model; lookups of unknown signals, unwatch, graph
// replacement and removal, batch runs, faults, and readers that never block the loop.
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include <sot/error.hpp>
#include <sot/runtime.hpp>

#include "runtime_fixtures.hpp"

namespace sot::test {
namespace {

using namespace std::chrono_literals;

constexpr double kPeriod = 1e-3;
constexpr double kTolerance = 1e-12;
const std::vector<std::string> kWatched = {"IP.state", "K.force", "K.state"};

/// The tutorial loop by direct calls: states[n] after n ticks, forces[n] the force that tick
/// n - 1 computed (0 before the first tick, the output's initial value).
struct Reference {
  std::vector<tutorial::State> states;
  std::vector<double> forces;
};

Reference reference(const tutorial::State& initial, std::int64_t ticks) {
  const tutorial::PendulumParameters params;
  const Eigen::RowVector4d gain = pendulumGain();
  Reference r;
  r.states.push_back(initial);
  r.forces.push_back(0.0);
  for (std::int64_t t = 0; t < ticks; ++t) {
    const double f = -gain.dot(r.states.back());
    r.states.push_back(tutorial::pendulumStep(params, r.states.back(), f, kPeriod));
    r.forces.push_back(f);
  }
  return r;
}

/// A snapshot of kWatched with the expected types and sizes, and its time matching its tick.
bool wellFormed(const SignalSnapshot& s) {
  return s.values.size() == 3 && s.present == std::vector<bool>{true, true, true} &&
         s.values[0].type() == ValueType::Vector && s.values[0].asVector().size() == 4 &&
         s.values[1].type() == ValueType::Double && s.values[2].type() == ValueType::Vector &&
         s.values[2].asVector().size() == 4 && s.time == static_cast<double>(s.tick) * kPeriod;
}

/// How far a snapshot of kWatched is from the reference at the snapshot's own tick; infinite
/// when it is malformed or beyond the reference.
double deviation(const SignalSnapshot& s, const Reference& ref) {
  if (!wellFormed(s) || s.tick < 0 || static_cast<std::size_t>(s.tick) >= ref.states.size()) {
    return std::numeric_limits<double>::infinity();
  }
  const auto n = static_cast<std::size_t>(s.tick);
  const tutorial::State state = s.values[0].asVector();
  const tutorial::State input = s.values[2].asVector();
  return std::max({(state - ref.states[n]).cwiseAbs().maxCoeff(),
                   (input - ref.states[n]).cwiseAbs().maxCoeff(),
                   std::abs(s.values[1].asDouble() - ref.forces[n])});
}

/// The pendulum loop with its controller renamed K2: K.force does not exist there.
std::unique_ptr<Graph> makeRenamedGraph(const tutorial::State& initial) {
  auto g = std::make_unique<Graph>("renamed", kPeriod);
  Entity& ip = g->pool.create(tutorialFactory(), "InvertedPendulum", "IP");
  Entity& k = g->pool.create(tutorialFactory(), "FeedbackController", "K2");
  g->pool.plug("IP.state", "K2.state");
  g->pool.plug("K2.force", "IP.force");
  k.call("setGain", {Value(Vector(pendulumGain().transpose()))});
  ip.signal("state").setValue(Value(Vector(initial)));
  g->scheduler.compile();
  return g;
}

// ---------------------------------------------------------------------------------------------

TEST(rt_runtime_snapshot, EverySnapshotHoldsValuesOfItsOwnTick) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  const std::shared_ptr<const SignalWatch> watch = rt.watch(kWatched);
  EXPECT_EQ(watch->signals(), kWatched);
  EXPECT_EQ(watch->latestTick(), 0) << "published once when created";
  std::atomic<bool> done{false};
  // A subscriber that reads whenever something new was published, and a slower poller: they
  // also take turns on the readers' mutex.
  auto reader = [&](std::vector<SignalSnapshot>& seen, bool subscriber) {
    std::uint64_t last = 0;
    while (!done.load()) {
      if (!subscriber || watch->latestSequence() != last) {
        SignalSnapshot s;
        watch->read(s);
        last = s.sequence;
        seen.push_back(std::move(s));
      }
      std::this_thread::sleep_for(subscriber ? 50us : 700us);
    }
  };
  std::vector<SignalSnapshot> bySubscriber;
  std::vector<SignalSnapshot> byPoller;
  std::thread a(reader, std::ref(bySubscriber), true);
  std::thread b(reader, std::ref(byPoller), false);
  rt.start();
  const bool reached = waitUntil([&] { return rt.status().tick >= 300; });
  done.store(true);
  a.join();
  b.join();
  rt.stop();
  ASSERT_TRUE(reached);
  const Reference ref = reference(initial, rt.status().tick);
  for (const std::vector<SignalSnapshot>* seen : {&bySubscriber, &byPoller}) {
    ASSERT_GT(seen->size(), 20u);
    std::int64_t previous = -1;
    for (const SignalSnapshot& s : *seen) {
      ASSERT_LT(deviation(s, ref), kTolerance) << "snapshot of tick " << s.tick;
      EXPECT_GE(s.tick, previous) << "ticks never go back";
      EXPECT_EQ(s.sequence, static_cast<std::uint64_t>(s.tick) + 1) << "one per tick, and one";
      previous = s.tick;
    }
  }
  EXPECT_GT(bySubscriber.back().tick - bySubscriber.front().tick, 200);
  EXPECT_EQ(watch->latestTick(), rt.status().tick);
  EXPECT_EQ(watch->reallocations(), 0u);
}

TEST(rt_runtime_snapshot, UnknownSignalsAreRefusedByName) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  rt.start(true);
  EXPECT_EQ(codeOf([&] { rt.watch({"IP.state", "K.forc"}); }), ErrorCode::NotFound);
  EXPECT_EQ(messageOf([&] { rt.watch({"Nope.state"}); }),
            "Runtime::watch: signal 'Nope.state' in graph 'pendulum': no entity named 'Nope'");
  EXPECT_EQ(messageOf([&] {
              rt.watch({"IP.state", "K.forc"});
            }),
            "Runtime::watch: signal 'K.forc' in graph 'pendulum': entity K has no signal 'forc' "
            "(signals: state, gain, force)");
  EXPECT_EQ(messageOf([&] { rt.watch({"IPstate"}); }),
            "Runtime::watch: signal 'IPstate' in graph 'pendulum': invalid signal name "
            "'IPstate': expected 'entity.signal'");
  EXPECT_EQ(rt.status().state, RunState::Paused) << "the loop goes on";
  rt.stop();
}

TEST(rt_runtime_snapshot, UnwatchStopsPublishingAndDroppedHandlesArePruned) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state"});
  std::weak_ptr<const SignalWatch> dropped = rt.watch({"K.force"});
  EXPECT_FALSE(dropped.expired()) << "the runtime holds it until the next watch request";
  ASSERT_TRUE(rt.runBatch(10));
  EXPECT_EQ(watch->latestTick(), 10);
  EXPECT_TRUE(rt.unwatch(watch));
  EXPECT_TRUE(dropped.expired());
  EXPECT_FALSE(rt.unwatch(watch));
  ASSERT_TRUE(rt.runBatch(10));
  EXPECT_EQ(watch->latestTick(), 10);
  const SignalSnapshot s = watch->read();
  EXPECT_EQ(s.tick, 10);
  EXPECT_EQ(s.sequence, 11u);
  EXPECT_EQ(tutorial::State(s.values[0].asVector()), directPendulum(initial, 10, kPeriod));
}

TEST(rt_runtime_snapshot, ReplacedGraphsAreLookedUpAgain) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "K.force"});
  ASSERT_TRUE(rt.runBatch(10));
  EXPECT_EQ(watch->read().present, (std::vector<bool>{true, true}));
  EXPECT_EQ(watch->reallocations(), 0u);

  std::unique_ptr<Graph> old = rt.replaceGraph(makeRenamedGraph(tilted(-0.2)));
  old.reset();  // the watch holds no pointer into it
  SignalSnapshot s = watch->read();
  EXPECT_EQ(s.tick, 10) << "published by the replacement itself";
  EXPECT_EQ(s.present, (std::vector<bool>{true, false}));
  EXPECT_EQ(tutorial::State(s.values[0].asVector()), tilted(-0.2));
  EXPECT_TRUE(s.values[1].isNone());
  ASSERT_TRUE(rt.runBatch(5));
  watch->read(s);
  EXPECT_EQ(s.tick, 15);
  EXPECT_LT((tutorial::State(s.values[0].asVector()) - directPendulum(tilted(-0.2), 5, kPeriod))
                .cwiseAbs()
                .maxCoeff(),
            kTolerance);
  EXPECT_TRUE(s.values[1].isNone());
  // A double became None: each of the three buffers converts once at most.
  EXPECT_GE(watch->reallocations(), 1u);
  EXPECT_LE(watch->reallocations(), 3u);

  old = rt.replaceGraph(makePendulumGraph(kPeriod, tilted(0.3), "back"));
  ASSERT_TRUE(rt.runBatch(3));
  watch->read(s);
  EXPECT_EQ(s.present, (std::vector<bool>{true, true}));
  const Reference ref = reference(tilted(0.3), 3);
  EXPECT_LT((tutorial::State(s.values[0].asVector()) - ref.states[3]).cwiseAbs().maxCoeff(),
            kTolerance);
  EXPECT_LT(std::abs(s.values[1].asDouble() - ref.forces[3]), kTolerance);
}

TEST(rt_runtime_snapshot, SignalsRemovedByARequestReadAsMissing) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "K.force"});
  ASSERT_TRUE(rt.runBatch(2));
  rt.execute([](Graph& g) {
    g.pool.remove("K");  // IP.force falls back to its constant 0
    g.scheduler.compile();
  });
  ASSERT_TRUE(rt.runBatch(2));
  const SignalSnapshot s = watch->read();
  EXPECT_EQ(s.tick, 4);
  EXPECT_EQ(s.present, (std::vector<bool>{true, false}));
  EXPECT_TRUE(s.values[1].isNone());
}

/// An entity that adds and removes one of its own signals at run time, as a SOT's push and
/// remove do with their managed inputs.
class Sockets : public Entity {
 public:
  explicit Sockets(const std::string& name) : Entity(name) {}
  void open(double value) {
    extra_ = std::make_unique<Input<double>>(this, "extra");
    extra_->setValue(Value(value));
  }
  void close() { extra_.reset(); }

 private:
  std::unique_ptr<Input<double>> extra_;
};

TEST(rt_runtime_snapshot, SignalsTheirEntityRemovesReadAsMissingThenBack) {
  std::unique_ptr<Graph> graph = makePendulumGraph(kPeriod, tilted(0.1));
  auto& sockets = addEntity<Sockets>(*graph, "S");
  sockets.open(2.5);
  graph->scheduler.compile();
  Runtime rt(std::move(graph));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "S.extra"});
  ASSERT_TRUE(rt.runBatch(2));
  EXPECT_EQ(watch->read().values[1].asDouble(), 2.5);
  // The signal is destroyed: the watch must not read it through its old pointer (it crashed so).
  rt.execute([&](Graph&) { sockets.close(); });
  ASSERT_TRUE(rt.runBatch(2));
  SignalSnapshot s = watch->read();
  EXPECT_EQ(s.tick, 4);
  EXPECT_EQ(s.present, (std::vector<bool>{true, false}));
  EXPECT_TRUE(s.values[1].isNone());
  rt.execute([&](Graph&) { sockets.open(-1.0); });
  ASSERT_TRUE(rt.runBatch(1));
  watch->read(s);
  EXPECT_EQ(s.present, (std::vector<bool>{true, true}));
  EXPECT_EQ(s.values[1].asDouble(), -1.0);
}

TEST(rt_runtime_snapshot, ReplacingGraphsWhileReadersReadIsSafe) {
  Runtime rt(makePendulumGraph(kPeriod, tilted(0.1)));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "K.force"});
  std::atomic<bool> done{false};
  std::atomic<std::int64_t> malformed{0};
  std::atomic<std::int64_t> missing{0};
  std::thread reader([&] {
    SignalSnapshot s;
    while (!done.load()) {
      watch->read(s);
      const bool ok =
          s.present[0] && s.values[0].type() == ValueType::Vector &&
          (s.present[1] ? s.values[1].type() == ValueType::Double : s.values[1].isNone());
      if (!ok) ++malformed;
      if (!s.present[1]) ++missing;
      std::this_thread::sleep_for(20us);
    }
  });
  rt.start();
  for (int i = 0; i < 20; ++i) {
    const std::int64_t tick = rt.status().tick;
    std::unique_ptr<Graph> next =
        i % 2 == 0 ? makeRenamedGraph(tilted(0.1)) : makePendulumGraph(kPeriod, tilted(0.1));
    rt.replaceGraph(std::move(next)).reset();
    ASSERT_TRUE(waitUntil([&] { return rt.status().tick >= tick + 3; }));
  }
  done.store(true);
  reader.join();
  rt.stop();
  EXPECT_EQ(malformed.load(), 0);
  EXPECT_GT(missing.load(), 0) << "the reader saw the renamed graphs";
  EXPECT_FALSE(rt.status().faulted);
}

TEST(rt_runtime_snapshot, BatchRunsPublishEveryTick) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  const std::shared_ptr<const SignalWatch> watch = rt.watch(kWatched);
  const Reference ref = reference(initial, 50);
  SignalSnapshot s;
  std::int64_t checked = 0;
  ASSERT_TRUE(rt.runBatch(50, [&](const Graph& g, std::int64_t tick) {
    watch->read(s);
    EXPECT_EQ(s.tick, tick + 1);
    EXPECT_EQ(s.values[0], Value(Vector(pendulumState(g)))) << "bit for bit";
    EXPECT_LT(deviation(s, ref), kTolerance) << "tick " << tick;
    ++checked;
  }));
  EXPECT_EQ(checked, 50);
  EXPECT_EQ(watch->latestSequence(), 51u);
}

TEST(rt_runtime_snapshot, TicksDuringAFaultPublishTheHeldValues) {
  const tutorial::State initial = tilted(0.1);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  const std::shared_ptr<const SignalWatch> watch = rt.watch({"IP.state", "K.force"});
  ASSERT_TRUE(rt.runBatch(5));
  rt.execute(
      [](Graph& g) { g.pool.entity("K").signal("gain").setValue(Value(Vector(Vector::Zero(3)))); });
  EXPECT_FALSE(rt.runBatch(5));
  EXPECT_EQ(watch->latestTick(), 10) << "the clock goes on";
  const SignalSnapshot s = watch->read();
  EXPECT_EQ(s.tick, 10);
  EXPECT_EQ(tutorial::State(s.values[0].asVector()), directPendulum(initial, 5, kPeriod))
      << "the state held since the fault";
}

TEST(rt_runtime_snapshot, ReadersHammeringNeverBlockTheLoopNorSeeTornSnapshots) {
  const tutorial::State initial = tilted(0.1);
  const Reference ref = reference(initial, 20000);
  Runtime rt(makePendulumGraph(kPeriod, initial));
  const std::shared_ptr<const SignalWatch> watch = rt.watch(kWatched);
  std::atomic<bool> done{false};
  std::atomic<std::int64_t> reads{0};
  std::atomic<std::int64_t> torn{0};
  std::atomic<std::int64_t> backwards{0};
  std::thread hammer([&] {
    SignalSnapshot s;
    std::int64_t previous = -1;
    while (!done.load(std::memory_order_relaxed)) {
      watch->read(s);
      if (!(deviation(s, ref) < kTolerance)) ++torn;
      if (s.tick < previous) ++backwards;
      previous = s.tick;
      ++reads;
    }
  });
  rt.start();
  const std::int64_t from = rt.status().tick;
  const bool reached = waitUntil([&] { return rt.status().tick >= from + 300; });
  done.store(true);
  hammer.join();
  rt.stop();
  EXPECT_TRUE(reached) << "the loop kept ticking";
  EXPECT_EQ(torn.load(), 0);
  EXPECT_EQ(backwards.load(), 0);
  EXPECT_GT(reads.load(), 300);
  EXPECT_EQ(watch->latestTick(), rt.status().tick);
  EXPECT_EQ(watch->reallocations(), 0u);
}

}  // namespace
}  // namespace sot::test
