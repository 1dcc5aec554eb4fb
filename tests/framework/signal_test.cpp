#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include <sot/error.hpp>
#include <sot/pool.hpp>

#include "test_signals.hpp"

namespace sot {
namespace {

using test::Clock;
using test::Offset;
using test::Sum;

TEST(Signal, AStoredPoseStartsAsTheIdentity) {
  Output<Homogeneous> pose(nullptr, "pose");
  EXPECT_EQ(pose.peek().asHomogeneous(), Homogeneous::Identity());
  Output<Vector> v(nullptr, "v");
  EXPECT_EQ(v.peek().asVector().size(), 0);
}

TEST(Signal, ADependencyListBuiltAtRunTimeIsFollowed) {
  // What a task with N features does: N inputs, known only at run time.
  Entity e("e");
  std::vector<std::unique_ptr<Input<double>>> inputs;
  std::vector<SignalBase*> deps;
  for (int i = 0; i < 70; ++i) {
    inputs.push_back(std::make_unique<Input<double>>(&e, "in" + std::to_string(i)));
    inputs.back()->setConstant(1.0);
    deps.push_back(inputs.back().get());
  }
  Output<double> sum(&e, "sum");
  int calls = 0;
  sum.setFunction(
      [&](double& y, Time t) {
        ++calls;
        y = 0;
        for (auto& in : inputs) y += (*in)(t);
      },
      deps);
  EXPECT_EQ(sum.dependencies().size(), 70u);
  EXPECT_EQ(sum(1), 70.0);
  EXPECT_EQ(sum(2), 70.0);
  EXPECT_EQ(calls, 1) << "nothing changed";
  inputs[69]->setConstant(2.0);
  EXPECT_EQ(sum(3), 71.0);
  EXPECT_EQ(calls, 2);
}

TEST(Signal, ConstantOutputNeverCallsItsCallback) {
  Offset e("e");
  e.x.setConstant(2.0);
  e.y.setConstant(10.0);
  EXPECT_EQ(e.y(5), 10.0);
  EXPECT_EQ(e.y(6), 10.0);
  EXPECT_EQ(e.computations, 0);
  EXPECT_EQ(e.y.status(), SignalStatus::Constant);
}

TEST(Signal, RestoredCallbackComputesAgain) {
  Offset e("e");
  e.x.setConstant(2.0);
  e.y.setConstant(10.0);
  e.y.restoreCallback();
  EXPECT_EQ(e.y.status(), SignalStatus::Computed);
  EXPECT_EQ(e.y(1), 3.0);
  EXPECT_EQ(e.computations, 1);
}

TEST(Signal, OnChangeSignalIsComputedOnceWhileInputsStay) {
  Offset e("e");
  e.x.setConstant(2.0);
  EXPECT_EQ(e.y(0), 3.0);
  EXPECT_EQ(e.y(1), 3.0);
  EXPECT_EQ(e.y(7), 3.0);
  EXPECT_EQ(e.computations, 1);
  EXPECT_EQ(e.y.time(), 0);
}

TEST(Signal, EveryTickSignalRecomputesOncePerNewTime) {
  Clock c("c");
  EXPECT_EQ(c.value(3), 3.0);
  EXPECT_EQ(c.value(3), 3.0);
  EXPECT_EQ(c.computations, 1);
  EXPECT_EQ(c.value(4), 4.0);
  EXPECT_EQ(c.computations, 2);
  // An earlier time is not "later than s.t": no recomputation, the latest value stays.
  EXPECT_EQ(c.value(2), 4.0);
  EXPECT_EQ(c.computations, 2);
}

TEST(Signal, AProvisionalValueGivesWayToAChangeBeforeItsTick) {
  Offset e("e");
  e.x.setConstant(1.0);
  EXPECT_EQ(e.y(5), 2.0);
  e.x.setConstant(2.0);
  EXPECT_EQ(e.y(5), 2.0) << "without the scope, a value of t is kept for t";
  {
    const ProvisionalScope ahead;
    EXPECT_EQ(e.y(6), 3.0);
  }
  e.x.setConstant(3.0);
  EXPECT_TRUE(e.y.isOutdated(6));
  EXPECT_EQ(e.y(6), 4.0) << "the change made after the provisional read is seen at 6";
  EXPECT_EQ(e.computations, 3);
  e.x.setConstant(4.0);
  EXPECT_EQ(e.y(6), 4.0) << "computed at 6 for good now: the change shows at 7";
  EXPECT_EQ(e.y(7), 5.0);
}

TEST(Signal, AProvisionalValueWithNothingChangedIsTheTicksValue) {
  Offset e("e");
  e.x.setConstant(1.0);
  {
    const ProvisionalScope ahead;
    EXPECT_EQ(e.y(5), 2.0);
  }
  e.y.update(5);
  EXPECT_EQ(e.y(5), 2.0);
  EXPECT_EQ(e.computations, 1);
  Clock c("c");
  {
    const ProvisionalScope ahead;
    EXPECT_EQ(c.value(4), 4.0);
  }
  EXPECT_FALSE(c.value.isOutdated(4)) << "an every-tick policy alone does not outdate it at 4";
  EXPECT_EQ(c.value(4), 4.0);
  EXPECT_EQ(c.computations, 1);
}

TEST(Signal, AChangeReachesThroughAChainOfProvisionalValues) {
  Offset a("a");
  Offset b("b");
  b.x.plug(a.y);
  a.x.setConstant(1.0);
  {
    const ProvisionalScope ahead;
    EXPECT_EQ(b.y(3), 3.0);
  }
  a.x.setConstant(5.0);
  EXPECT_TRUE(b.y.isOutdated(3));
  EXPECT_EQ(b.y(3), 7.0);
  EXPECT_EQ(a.computations, 2);
  EXPECT_EQ(b.computations, 2);
}

TEST(Signal, TheTickConfirmsAProvisionalValueItFindsCurrent) {
  Offset e("e");
  e.x.setConstant(1.0);
  {
    const ProvisionalScope ahead;
    EXPECT_EQ(e.y(5), 2.0);
  }
  e.y.update(5);  // the tick: nothing changed, the value is the tick's own now
  e.x.setConstant(2.0);
  EXPECT_EQ(e.y(5), 2.0) << "as if the tick had computed it: kept for 5";
  EXPECT_EQ(e.computations, 1);
  EXPECT_EQ(e.y(6), 3.0);
}

TEST(Signal, PluggedInputFollowsItsSource) {
  Clock c("c");
  Offset e("e");
  e.x.plug(c.value);
  EXPECT_EQ(e.x.status(), SignalStatus::Plugged);
  EXPECT_EQ(e.y(1), 2.0);
  EXPECT_EQ(e.y(2), 3.0);
  EXPECT_EQ(e.computations, 2);
  EXPECT_EQ(e.x.time(), 2);
}

TEST(Signal, DependencyRecomputedLaterMakesDependentOutdated) {
  Clock c("c");
  Offset e("e");
  e.x.plug(c.value);
  EXPECT_EQ(e.y(1), 2.0);
  // Someone else reads the source at t=2: it is recomputed later than e.y.
  EXPECT_EQ(c.value(2), 2.0);
  EXPECT_TRUE(e.y.isOutdated(3));
  EXPECT_EQ(e.y(3), 4.0);
  EXPECT_EQ(e.computations, 2);
}

TEST(Signal, NotOutdatedAtItsOwnTimeEvenIfAnInputChanged) {
  Offset e("e");
  e.x.setConstant(1.0);
  EXPECT_EQ(e.y(4), 2.0);
  e.x.setConstant(5.0);
  // t > s.t fails: the new constant shows at the next time.
  EXPECT_FALSE(e.y.isOutdated(4));
  EXPECT_EQ(e.y(4), 2.0);
  EXPECT_TRUE(e.y.isOutdated(5));
  EXPECT_EQ(e.y(5), 6.0);
}

TEST(Signal, AChangeAfterAReadAtTheSameTimeIsSeenIfTheSignalIsOlder) {
  // The seed's rule compares t with the last recomputation, not the last read.
  Offset e("e");
  e.x.setConstant(1.0);
  EXPECT_EQ(e.y(4), 2.0);
  EXPECT_EQ(e.y(6), 2.0);  // read, not recomputed: e.y.t stays 4
  EXPECT_EQ(e.y.time(), 4);
  e.x.setConstant(5.0);
  EXPECT_TRUE(e.y.isOutdated(6));
  EXPECT_EQ(e.y(6), 6.0);
  EXPECT_EQ(e.computations, 2);
}

TEST(Signal, DependenciesMustBelongToTheSameEntity) {
  Offset a("a");
  Offset b("b");
  try {
    Output<double> bad(&b, "bad", [](double& v, Time) { v = 0; }, {&a.y});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "signal b.bad cannot depend on a.y, a signal of another entity");
  }
}

TEST(Signal, StoredOutputsAreWrittenByTheirEntity) {
  Output<double> stored(nullptr, "s");
  EXPECT_EQ(stored.status(), SignalStatus::Stored);
  stored.write(3.0, 7);
  EXPECT_EQ(stored.time(), 7);
  EXPECT_EQ(stored.value(), 3.0);
  stored.setValue(Value(4.0));
  EXPECT_EQ(stored.status(), SignalStatus::Stored);
  EXPECT_EQ(stored.value(), 4.0);
}

TEST(Signal, PeriodLimitsRecomputation) {
  Clock c("c");
  Offset e("e");
  e.x.plug(c.value);
  e.y.setPeriod(3);
  std::vector<double> seen;
  for (Time t = 0; t < 8; ++t) seen.push_back(e.y(t));
  EXPECT_EQ(seen, (std::vector<double>{1, 1, 1, 4, 4, 4, 7, 7}));
  EXPECT_EQ(e.computations, 3);
  EXPECT_THROW(e.y.setPeriod(0), Error);
}

TEST(Signal, UnplugFallsBackToConstantAndDependentsNotice) {
  Clock c("c");
  Offset e("e");
  e.x.setConstant(100.0);
  e.x.plug(c.value);
  EXPECT_EQ(e.y(1), 2.0);
  e.x.unplug();
  EXPECT_EQ(e.x.status(), SignalStatus::Constant);
  EXPECT_EQ(e.y(2), 101.0);
  EXPECT_TRUE(c.value.consumers().empty());
}

TEST(Signal, UnplugWithoutConstantReportsUnplugged) {
  Clock c("c");
  Offset e("e");
  e.x.plug(c.value);
  e.x.unplug();
  EXPECT_EQ(e.x.status(), SignalStatus::Unplugged);
  try {
    e.x.read(3);
    FAIL() << "expected NotPlugged";
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::NotPlugged);
    EXPECT_NE(std::string(err.what()).find("e.x"), std::string::npos);
  }
}

TEST(Signal, ReplugToAnotherSourceRecomputesEvenWithEqualVersions) {
  Offset a("a", 0.0);
  Offset b("b", 0.0);
  a.x.setConstant(1.0);
  b.x.setConstant(2.0);
  Offset e("e");
  e.x.plug(a.y);
  EXPECT_EQ(e.y(1), 2.0);
  EXPECT_EQ(b.y(1), 2.0);  // b.y now has the same version as a.y
  ASSERT_EQ(a.y.version(), b.y.version());
  e.x.plug(b.y);
  EXPECT_EQ(e.y(2), 3.0);
}

TEST(Signal, ConstantOverridesCallbackAndPropagates) {
  Clock c("c");
  Offset e("e");
  e.x.plug(c.value);
  EXPECT_EQ(e.y(1), 2.0);
  c.value.setConstant(-5.0);
  EXPECT_EQ(c.value.status(), SignalStatus::Constant);
  EXPECT_EQ(e.y(2), -4.0);
  EXPECT_EQ(c.value(3), -5.0);
  EXPECT_EQ(c.computations, 1);
}

TEST(Signal, DiamondComputesEachSignalOncePerTick) {
  Clock c("c");
  Offset l("l");
  Offset r("r", 2.0);
  Sum s("s");
  l.x.plug(c.value);
  r.x.plug(c.value);
  s.a.plug(l.y);
  s.b.plug(r.y);
  for (Time t = 0; t < 5; ++t) EXPECT_EQ(s.sum(t), 2.0 * t + 3.0);
  EXPECT_EQ(c.computations, 5);
  EXPECT_EQ(l.computations, 5);
  EXPECT_EQ(r.computations, 5);
  EXPECT_EQ(s.computations, 5);
}

TEST(Signal, PlugChecksTypes) {
  Offset e("e");
  Input<Vector> v(nullptr, "v");
  try {
    v.SignalBase::plug(e.y);
    FAIL() << "expected TypeMismatch";
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::TypeMismatch);
    EXPECT_NE(std::string(err.what()).find("e.y (double)"), std::string::npos);
    EXPECT_NE(std::string(err.what()).find("v (vector)"), std::string::npos);
  }
  EXPECT_EQ(v.status(), SignalStatus::Unplugged);
  EXPECT_THROW(e.y.plug(e.y), Error);  // into an output
  Offset f("f");
  EXPECT_THROW(f.x.SignalBase::plug(e.x), Error);  // from an input
}

TEST(Signal, SetValueChecksTypeSizeAndFiniteness) {
  Input<Vector> v(nullptr, "v", Shape{3});
  EXPECT_THROW(v.setValue(Value(1.0)), Error);
  EXPECT_THROW(v.setValue(Value(Vector::Zero(2))), Error);
  Vector bad = Vector::Zero(3);
  bad(1) = std::numeric_limits<double>::quiet_NaN();
  try {
    v.setValue(Value(bad));
    FAIL();
  } catch (const Error& err) {
    EXPECT_NE(std::string(err.what()).find("signal v: non-finite"), std::string::npos);
  }
  v.setValue(Value(Vector::Ones(3)));
  EXPECT_EQ(v.value(), Vector::Ones(3));
  Input<double> d(nullptr, "d");
  d.setValue(Value(2));  // an integer is a valid double
  EXPECT_EQ(d.value(), 2.0);
}

TEST(Signal, CycleIsRefusedNamingTheSignals) {
  Offset a("a");
  Offset b("b");
  Offset c("c");
  a.x.setConstant(0.0);
  b.x.plug(a.y);
  c.x.plug(b.y);
  try {
    a.x.plug(c.y);
    FAIL() << "expected Cycle";
  } catch (const Error& err) {
    EXPECT_EQ(err.code(), ErrorCode::Cycle);
    EXPECT_STREQ(err.what(),
                 "plugging c.y into a.x would close a cycle: a.x -> a.y -> b.x -> b.y -> c.x -> "
                 "c.y -> a.x");
  }
  EXPECT_EQ(a.x.status(), SignalStatus::Constant);
  EXPECT_EQ(c.y(1), 3.0);
}

TEST(Signal, SelfLoopThroughOneEntityIsACycle) {
  Offset a("a");
  EXPECT_THROW(a.x.plug(a.y), Error);
}

TEST(Signal, DestroyedSourceLeavesConsumersSafe) {
  Offset e("e");
  e.x.setConstant(7.0);
  {
    Clock c("c");
    e.x.plug(c.value);
    EXPECT_EQ(e.y(1), 2.0);
  }
  EXPECT_EQ(e.x.status(), SignalStatus::Constant);
  EXPECT_EQ(e.y(2), 8.0);
}

TEST(Signal, IsOutdatedAgreesWithRecomputation) {
  Clock c("c");
  Offset e("e");
  e.x.plug(c.value);
  e.y.setPeriod(2);
  for (Time t = 0; t < 10; ++t) {
    bool outdated = e.y.isOutdated(t);
    int before = e.computations;
    e.y(t);
    EXPECT_EQ(outdated, e.computations > before) << "t=" << t;
  }
}

TEST(Signal, GenericAccessReadsAndPeeks) {
  Offset e("e");
  e.x.setValue(Value(1.5));
  EXPECT_EQ(e.y.read(0).asDouble(), 2.5);
  EXPECT_EQ(e.y.peek().asDouble(), 2.5);
  EXPECT_EQ(e.y.fullName(), "e.y");
  EXPECT_EQ(e.y.dependencies(), std::vector<SignalBase*>{&e.x});
}

}  // namespace
}  // namespace sot
