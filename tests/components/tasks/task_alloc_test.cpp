// Once sizes are known, evaluating the tasks allocates nothing; a feature that changes size
// costs allocations at that tick only.
#include "../../rt/alloc_counter.hpp"
#include "tasks_fixture.hpp"

namespace sot::test {
namespace {

class TaskAllocTest : public TasksTest {
 protected:
  void SetUp() override {
    pool_.add(std::make_unique<WaveFeature>("w1", 3, 7));
    pool_.add(std::make_unique<WaveFeature>("w2", 6, 7));
    constant("c", Vector::Ones(2), Matrix::Ones(2, 7), Vector::Zero(2));
    Entity& t = create("Task", "T");
    for (const char* f : {"w1", "w2", "c"}) t.call("add", {Value(f)});
    t.call("setWithDerivative", {Value(true)});
    create("GainAdaptive", "G").call("set", {Value(3.0), Value(0.5), Value(4.0)});
    pool_.plug("T.error", "G.error");
    pool_.plug("G.gain", "T.controlGain");
    create("TaskUnilateral", "U").call("add", {Value("w2")});
    pool_.signal("U.positionInf").setValue(Value(Vector(Vector::Constant(6, -0.5))));
    pool_.signal("U.positionSup").setValue(Value(Vector(Vector::Constant(6, 2.0))));
    for (const char* s :
         {"T.task", "T.jacobian", "T.errorNorm", "U.taskMin", "U.taskMax", "U.jacobian"}) {
      scheduler_.addSignal(s);
    }
    scheduler_.compile();
  }

  /// Ticks [from, to) and returns the heap calls they made.
  std::uint64_t allocationsOver(Time from, Time to) {
    const AllocWindow window;
    for (Time t = from; t < to; ++t) {
      if (!scheduler_.tick(t, 1e-3)) return ~0ull;
    }
    return window.delta().total();
  }

  Scheduler scheduler_{pool_};
};

TEST_F(TaskAllocTest, EvaluatingTasksAllocatesNothing) {
  ASSERT_NE(allocationsOver(0, 3), ~0ull) << scheduler_.fault();
  EXPECT_EQ(allocationsOver(3, 503), 0u);
  // The values did move: the wave features recompute at every tick.
  EXPECT_NE(pool_.signal("T.task").peek().asVector()[0],
            pool_.signal("T.task").peek().asVector()[1]);
  EXPECT_EQ(pool_.signal("T.task").time(), 502);
}

TEST_F(TaskAllocTest, AFeatureChangingSizeReallocatesOnlyThen) {
  ASSERT_NE(allocationsOver(0, 3), ~0ull) << scheduler_.fault();
  static_cast<ConstantFeature&>(pool_.entity("c"))
      .set(Vector::Ones(4), Matrix::Ones(4, 7), Vector::Zero(4));
  EXPECT_GT(allocationsOver(3, 4), 0u);
  EXPECT_EQ(pool_.signal("T.task").peek().asVector().size(), 13);
  EXPECT_EQ(allocationsOver(4, 104), 0u);
}

}  // namespace
}  // namespace sot::test
