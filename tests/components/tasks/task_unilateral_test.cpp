// TaskUnilateral: the bounds on J qdot from bounds on the stacked error, free sides, the two
// uses it is for (the CoM inside the support polygon, a hand above a table), and refusals.
#include <cmath>
#include <limits>

#include "tasks_fixture.hpp"

namespace sot::test {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kMax = std::numeric_limits<double>::max();

class TaskUnilateralTest : public TasksTest {
 protected:
  void SetUp() override {
    com_ = &constant("com", Vector::Zero(2), Matrix::Identity(2, 2), Vector::Zero(2));
    create("TaskUnilateral", "U").call("add", {Value("com")});
  }
  void bounds(const Vector& inf, const Vector& sup) {
    pool_.signal("U.positionInf").setValue(Value(inf));
    pool_.signal("U.positionSup").setValue(Value(sup));
  }
  ConstantFeature* com_ = nullptr;
};

TEST_F(TaskUnilateralTest, BoundsAreGainTimesTheDistanceToEachBound) {
  const Vector e = randomVector(rng_, 2);
  com_->set(e, Matrix::Identity(2, 2), Vector::Zero(2));
  pool_.signal("U.controlGain").setValue(Value(4.0));
  bounds(Eigen::Vector2d(-1.5, -2.0), Eigen::Vector2d(1.5, 3.0));
  const Vector lo = vec("U.taskMin", 0), hi = vec("U.taskMax", 0);
  EXPECT_EQ(lo[0], 4.0 * (-1.5 - e[0]));
  EXPECT_EQ(lo[1], 4.0 * (-2.0 - e[1]));
  EXPECT_EQ(hi[0], 4.0 * (1.5 - e[0]));
  EXPECT_EQ(hi[1], 4.0 * (3.0 - e[1]));
  EXPECT_EQ(vec("U.error", 0), e);
  EXPECT_EQ(mat("U.jacobian", 0), Matrix(Matrix::Identity(2, 2)));
}

TEST_F(TaskUnilateralTest, FreeSidesAreInfinite) {
  bounds(Eigen::Vector2d(-kMax, 1e300), Eigen::Vector2d(kMax, 2.0));
  EXPECT_EQ(vec("U.taskMin", 0), Vector(Eigen::Vector2d(-kInf, -kInf)));
  EXPECT_EQ(vec("U.taskMax", 0), Vector(Eigen::Vector2d(kInf, 2.0)));
  // Empty bounds (the defaults) leave the whole side free.
  pool_.signal("U.positionSup").setValue(Value(Vector()));
  EXPECT_EQ(vec("U.taskMax", 1), Vector(Eigen::Vector2d(kInf, kInf)));
  create("TaskUnilateral", "V").call("add", {Value("com")});
  EXPECT_EQ(vec("V.taskMin", 0), Vector(Eigen::Vector2d(-kInf, -kInf)));
}

TEST_F(TaskUnilateralTest, TheComStaysInsideTheSupportPolygon) {
  // The CoM c (the error with a zero reference) moves with J qdot = u, and a solver would pick
  // u within [taskMin, taskMax] as close as it can to a request that pushes it out of the
  // support box. The distance d to the bound then shrinks at most by (1 - g dt) per step: the
  // exponential approach that never crosses.
  const Eigen::Vector2d lo(-0.05, -0.1), hi(0.1, 0.1);
  bounds(lo, hi);
  const double gain = 10.0, dt = 5e-3;
  pool_.signal("U.controlGain").setValue(Value(gain));
  Vector c = Eigen::Vector2d(0.0, 0.02);
  const Eigen::Vector2d push(2.0, -2.0);  // m/s, out through the +x and -y sides
  const double d0x = hi.x() - c[0], d0y = c[1] - lo.y();
  for (Time k = 0; k < 400; ++k) {
    com_->set(c, Matrix::Identity(2, 2), Vector::Zero(2));
    const Vector umin = vec("U.taskMin", k), umax = vec("U.taskMax", k);
    c += dt * push.cwiseMax(umin).cwiseMin(umax);
    const double steps = static_cast<double>(k + 1);
    ASSERT_LT(c[0], hi.x()) << k;
    ASSERT_GT(c[1], lo.y()) << k;
    // The request is clamped from the first step on: the distance follows (1 - g dt)^k.
    ASSERT_NEAR(hi.x() - c[0], d0x * std::pow(1 - gain * dt, steps), 1e-13) << k;
    ASSERT_NEAR(c[1] - lo.y(), d0y * std::pow(1 - gain * dt, steps), 1e-13) << k;
  }
}

TEST_F(TaskUnilateralTest, AHandAboveATable) {
  // The hand's height error z - z_table, bounded below only.
  constant("hand", Vector::Constant(1, 0.3), Matrix::Ones(1, 7), Vector::Zero(1));
  Entity& t = create("TaskUnilateral", "table");
  t.call("add", {Value("hand")});
  pool_.signal("table.positionInf").setValue(Value(Vector(Vector::Zero(1))));
  pool_.signal("table.controlGain").setValue(Value(2.0));
  EXPECT_EQ(vec("table.taskMin", 0)[0], -0.6) << "may go down, at most at 2 * height";
  EXPECT_EQ(vec("table.taskMax", 0)[0], kInf);
  static_cast<ConstantFeature&>(pool_.entity("hand"))
      .set(Vector::Constant(1, -0.1), Matrix::Ones(1, 7), Vector::Zero(1));
  EXPECT_NEAR(vec("table.taskMin", 1)[0], 0.2, 1e-16) << "below the table: must come back up";
}

TEST_F(TaskUnilateralTest, InconsistentBoundsFaultNamingTheEntry) {
  Scheduler s(pool_);
  s.addSignal("U.taskMin");
  bounds(Eigen::Vector2d(-1.0, 0.5), Eigen::Vector2d(1.0, 0.25));
  s.compile();
  EXPECT_FALSE(s.tick(0, 1e-3));
  EXPECT_STREQ(s.fault(),
               "signal U.positionInf: positionInf[1] = 0.5 is above positionSup[1] = 0.25");
  bounds(Vector::Zero(3), Vector());
  s.clearFault();
  EXPECT_FALSE(s.tick(1, 1e-3));
  EXPECT_STREQ(s.fault(),
               "signal U.positionInf: size 3 but the stacked error has size 2 (an "
               "empty bound leaves that side free)");
}

TEST_F(TaskUnilateralTest, ExportsItsFeatures) {
  const Params p = pool_.entity("U").currentParams();
  EXPECT_EQ(p.getStringList("features"), std::vector<std::string>{"com"});
}

}  // namespace
}  // namespace sot::test
