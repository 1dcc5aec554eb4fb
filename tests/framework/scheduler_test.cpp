#include <gtest/gtest.h>

#include <sot/error.hpp>
#include <sot/plugin.hpp>
#include <sot/pool.hpp>
#include <sot/scheduler.hpp>

#include "test_signals.hpp"

SOT_PLUGIN_DECLARE(tutorial);

namespace sot {
namespace {

template <class T>
T& add(Pool& pool, std::unique_ptr<T> e) {
  return static_cast<T&>(pool.add(std::move(e)));
}

/// Counts its ticks and records the input it saw, to check hook order and timing.
class Recorder : public Entity {
 public:
  explicit Recorder(const std::string& name) : Entity(name) {
    setPeriodic(true);
    evaluateEachTick(in);
  }
  void tick(const TickContext& ctx) override {
    seen.push_back(in(ctx.time));
    lastPeriod = ctx.period;
  }
  Input<double> in{this, "in"};
  std::vector<double> seen;
  double lastPeriod = 0;
};

TEST(Scheduler, OrdersDependenciesFirstAndComputesEachOncePerTick) {
  Pool pool;
  auto& c = add(pool, std::make_unique<test::Clock>("c"));
  auto& l = add(pool, std::make_unique<test::Offset>("l"));
  auto& r = add(pool, std::make_unique<test::Offset>("r"));
  auto& s = add(pool, std::make_unique<test::Sum>("s"));
  auto& rec = add(pool, std::make_unique<Recorder>("rec"));
  l.x.plug(c.value);
  r.x.plug(c.value);
  s.a.plug(l.y);
  s.b.plug(r.y);
  rec.in.plug(s.sum);
  Scheduler sched(pool);
  sched.compile();
  const auto& order = sched.schedule();
  ASSERT_EQ(order.size(), 4u);
  EXPECT_EQ(order.front(), &c.value);
  EXPECT_EQ(order.back(), &s.sum);
  for (Time t = 0; t < 10; ++t) ASSERT_TRUE(sched.tick(t, 0.005));
  EXPECT_EQ(c.computations, 10);
  EXPECT_EQ(l.computations, 10);
  EXPECT_EQ(s.computations, 10);
  ASSERT_EQ(rec.seen.size(), 10u);
  for (Time t = 0; t < 10; ++t) EXPECT_EQ(rec.seen[t], 2.0 * t + 2.0);
  EXPECT_EQ(rec.lastPeriod, 0.005);
  EXPECT_EQ(sched.periodicEntities(), std::vector<Entity*>{&rec});
}

TEST(Scheduler, RefusesAnUnpluggedInputNamingTheChain) {
  Pool pool;
  auto& l = add(pool, std::make_unique<test::Offset>("l"));
  auto& rec = add(pool, std::make_unique<Recorder>("rec"));
  rec.in.plug(l.y);
  Scheduler sched(pool);
  try {
    sched.compile();
    FAIL() << "expected NotPlugged";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotPlugged);
    EXPECT_STREQ(e.what(),
                 "signal l.x is not plugged and has no value (l.x <- needed by l.y <- needed by "
                 "rec.in)");
  }
  l.x.setConstant(1.0);
  EXPECT_NO_THROW(sched.compile());
}

TEST(Scheduler, FailedCompileKeepsThePreviousSchedule) {
  Pool pool;
  auto& l = add(pool, std::make_unique<test::Offset>("l"));
  auto& rec = add(pool, std::make_unique<Recorder>("rec"));
  l.x.setConstant(1.0);
  rec.in.plug(l.y);
  Scheduler sched(pool);
  sched.compile();
  auto before = sched.schedule();
  auto& m = add(pool, std::make_unique<test::Offset>("m"));
  sched.addSignal(m.y);
  EXPECT_THROW(sched.compile(), Error);
  EXPECT_EQ(sched.schedule(), before);
  EXPECT_FALSE(sched.tick(0, 0.001));  // the pool changed: the old schedule is stale
  m.x.setConstant(2.0);
  sched.compile();
  EXPECT_TRUE(sched.tick(0, 0.001));
  EXPECT_EQ(m.y.value(), 3.0);
}

TEST(Scheduler, RefusesToTickAStaleSchedule) {
  Pool pool;
  auto& c = add(pool, std::make_unique<test::Clock>("c"));
  Scheduler sched(pool);
  sched.addSignal(c.value);
  sched.compile();
  EXPECT_TRUE(sched.tick(0, 0.001));
  sched.removeSignal(c.value);
  pool.remove("c");
  EXPECT_FALSE(sched.tick(1, 0.001));
  EXPECT_STREQ(sched.fault(), "the graph changed since compile()");
  sched.compile();
  EXPECT_TRUE(sched.tick(1, 0.001));
}

/// The tutorial's pendulum and controller, plugged and compiled, then given a gain of the
/// wrong size (3 for a state of 4), which compile() would have refused: it fails at its first
/// computation.
struct MisconfiguredPendulum {
  MisconfiguredPendulum() {
    registerPlugin(factory, "tutorial", &sot_plugin_register_tutorial);
    pool.create(factory, "InvertedPendulum", "IP");
    pool.create(factory, "FeedbackController", "K");
    pool.plug("IP.state", "K.state");
    pool.plug("K.force", "IP.force");
    sched.compile();
    pool.signal("K.gain").setValue(Value(Vector::Zero(3)));
  }
  Factory factory;
  Pool pool;
  Scheduler sched{pool};
};

TEST(Scheduler, CompileRefusesAnInputOfTheWrongSizeNamingIt) {
  MisconfiguredPendulum p;
  try {
    p.sched.compile();
    ADD_FAILURE() << "a gain of the wrong size must be refused";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
    EXPECT_STREQ(e.what(), "signal K.gain: has size 3, expected size 4 (the size of K.state)");
  }
  const std::vector<ValidationIssue> issues = p.sched.validate();
  ASSERT_EQ(issues.size(), 1u);
  EXPECT_EQ(issues[0].entity, "K");
  EXPECT_EQ(issues[0].signal, "gain");
}

TEST(Scheduler, ComponentErrorLatchesAFaultNamingTheSignal) {
  MisconfiguredPendulum p;
  Pool& pool = p.pool;
  Scheduler& sched = p.sched;
  const Vector state = pool.signal("IP.state").peek().asVector();
  EXPECT_FALSE(sched.tick(0, 0.001));
  EXPECT_STREQ(sched.fault(), "signal K.gain: size 3, expected 4 (the size of state)");
  const Fault& f = sched.lastFault();
  EXPECT_EQ(f.code, ErrorCode::InvalidArgument);
  EXPECT_STREQ(f.entity.data(), "K");
  EXPECT_STREQ(f.signal.data(), "gain");
  EXPECT_EQ(f.tick, 0);
  EXPECT_TRUE(pool.entity("K").faulted()) << "latched on the entity too";
  EXPECT_STREQ(pool.entity("K").describe().fault.signal.data(), "gain");
  // The tick stopped before the pendulum's hook: it did not move.
  EXPECT_EQ(pool.signal("IP.state").peek().asVector(), state);
  // Latched: a repaired graph still computes nothing until the fault is cleared.
  pool.signal("K.gain").setValue(Value(Vector::Zero(4)));
  EXPECT_FALSE(sched.tick(1, 0.001));
  EXPECT_TRUE(sched.faulted());
  sched.compile();
  EXPECT_TRUE(sched.faulted()) << "compile() keeps a latched fault";
  sched.clearFault();
  EXPECT_FALSE(pool.entity("K").faulted());
  EXPECT_TRUE(sched.tick(1, 0.001)) << sched.fault();
}

TEST(Scheduler, EvaluateComputesTheNextTickAheadWithoutLatching) {
  MisconfiguredPendulum p;
  Pool& pool = p.pool;
  Scheduler& sched = p.sched;
  try {
    sched.evaluate(0);
    ADD_FAILURE() << "a gain of the wrong size must fail";
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "signal K.gain: size 3, expected 4 (the size of state)");
    EXPECT_EQ(e.code(), ErrorCode::InvalidArgument);
  }
  EXPECT_FALSE(sched.faulted()) << "evaluate latches nothing";
  EXPECT_FALSE(pool.entity("K").faulted());
  pool.signal("K.gain").setValue(Value(Vector::Constant(4, 1.0)));
  {
    const ProvisionalScope ahead;
    sched.evaluate(0);
  }
  const double ahead = pool.signal("K.force").peek().asDouble();
  EXPECT_TRUE(sched.tick(0, 0.001)) << sched.fault();
  EXPECT_EQ(pool.signal("K.force").peek().asDouble(), ahead) << "the tick computes the same";
}

TEST(Scheduler, LazyAndScheduledEvaluationAgree) {
  auto build = [](Pool& pool) {
    auto& c = add(pool, std::make_unique<test::Clock>("c", 0.5));
    auto& l = add(pool, std::make_unique<test::Offset>("l", 2.0));
    auto& s = add(pool, std::make_unique<test::Sum>("s"));
    l.x.plug(c.value);
    s.a.plug(l.y);
    s.b.plug(c.value);
    return &s;
  };
  Pool a;
  Pool b;
  test::Sum* sa = build(a);
  test::Sum* sb = build(b);
  Scheduler sched(a);
  sched.addSignal(sa->sum);
  sched.compile();
  for (Time t = 0; t < 50; ++t) {
    ASSERT_TRUE(sched.tick(t, 0.001));
    EXPECT_EQ(sa->sum.value(), sb->sum(t));
  }
}

}  // namespace
}  // namespace sot
