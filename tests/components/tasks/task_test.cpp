// Task: stacking order and sizes, the task formula with and without feed-forward, the adaptive
// gain plugged in, the exponential decay of a closed loop, features changed at run time.
#include <Eigen/LU>
#include <cmath>

#include "tasks_fixture.hpp"

namespace sot::test {
namespace {

class TaskTest : public TasksTest {
 protected:
  /// f1 (2 rows) and f2 (3 rows), both with nv = 4 columns, stacked in T in that order.
  void stackTwo() {
    e1_ = randomVector(rng_, 2);
    e2_ = randomVector(rng_, 3);
    d1_ = randomVector(rng_, 2);
    d2_ = randomVector(rng_, 3);
    j1_ = randomMatrix(rng_, 2, 4);
    j2_ = randomMatrix(rng_, 3, 4);
    constant("f1", e1_, j1_, d1_);
    constant("f2", e2_, j2_, d2_);
    create("Task", "T");
    pool_.entity("T").call("add", {Value("f1")});
    pool_.entity("T").call("add", {Value("f2")});
  }

  Vector e1_, e2_, d1_, d2_;
  Matrix j1_, j2_;
};

TEST_F(TaskTest, StacksErrorsAndJacobiansInTheOrderAdded) {
  stackTwo();
  Vector e(5);
  e << e1_, e2_;
  Matrix j(5, 4);
  j << j1_, j2_;
  EXPECT_EQ(vec("T.error", 0), e);
  EXPECT_EQ(mat("T.jacobian", 0), j);
  EXPECT_EQ(pool_.entity("T").call("list", {}), Value(ValueList{Value("f1"), Value("f2")}));
  // Each feature has managed inputs plugged to its outputs.
  const SignalBase& in = pool_.signal("T.jacobian_f2");
  EXPECT_TRUE(in.managed());
  EXPECT_EQ(in.source(), &pool_.signal("f2.jacobian"));
  EXPECT_EQ(pool_.signal("T.errordot_f1").source(), &pool_.signal("f1.errordot"));
}

TEST_F(TaskTest, TaskIsMinusGainTimesErrorAndErrorNormIsItsNorm) {
  stackTwo();
  pool_.signal("T.controlGain").setValue(Value(2.5));
  Vector e(5);
  e << e1_, e2_;
  const Vector task = vec("T.task", 0);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(task[i], -2.5 * e[i]) << i;
  double squares = 0;
  for (int i = 0; i < 5; ++i) squares += e[i] * e[i];
  // The norm is written with the task: current before anybody reads it.
  EXPECT_EQ(pool_.signal("T.errorNorm").time(), 0);
  EXPECT_DOUBLE_EQ(pool_.signal("T.errorNorm").peek().asDouble(), std::sqrt(squares));
  EXPECT_DOUBLE_EQ(num("T.errorNorm", 0), std::sqrt(squares));
  // The default gain is 1.
  create("Task", "U").call("add", {Value("f1")});
  EXPECT_EQ(vec("U.task", 0), Vector(-e1_));
}

TEST_F(TaskTest, TasksAreWhatASolverPushesForClients) {
  for (const char* type : {"Task", "TaskUnilateral"}) {
    Entity& t = create(type, std::string("m") + type);
    EXPECT_TRUE(t.metadata().hasRole("task")) << type;
    EXPECT_TRUE(t.commands().at("list").readOnly()) << type;
    EXPECT_FALSE(t.commands().at("add").readOnly()) << type;
  }
  const Entity& task = pool_.entity("mTask");
  EXPECT_TRUE(task.signal("errorNorm").metadata().hasRole("error_norm"));
  EXPECT_TRUE(task.commands().at("getWithDerivative").readOnly());
  EXPECT_FALSE(task.commands().at("setWithDerivative").readOnly());
}

TEST_F(TaskTest, FeedForwardSubtractsTheStackedErrordot) {
  stackTwo();
  Entity& t = pool_.entity("T");
  pool_.signal("T.controlGain").setValue(Value(0.5));
  EXPECT_FALSE(t.call("getWithDerivative", {}).asBool());
  t.call("setWithDerivative", {Value(true)});
  Vector e(5), d(5);
  e << e1_, e2_;
  d << d1_, d2_;
  EXPECT_EQ(vec("T.errorTimeDerivative", 1), d);
  const Vector task = vec("T.task", 1);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(task[i], -0.5 * e[i] - d[i]) << i;
  // Changing a feature's errordot alone changes the task.
  static_cast<ConstantFeature&>(pool_.entity("f2")).set(e2_, j2_, Vector::Zero(3));
  EXPECT_EQ(vec("T.task", 2).tail(3), Vector(-0.5 * e2_));
  t.call("setWithDerivative", {Value(false)});
  EXPECT_EQ(vec("T.task", 3).head(2), Vector(-0.5 * e1_));
}

TEST_F(TaskTest, FeedForwardNeedsAnErrordotWhichOtherwiseCountsAsZero) {
  constant("plain", Vector::Ones(2), Matrix::Ones(2, 3), Vector(), false);
  constant("f", Vector::Ones(1), Matrix::Ones(1, 3), Vector::Constant(1, 7.0));
  Entity& t = create("Task", "T");
  t.call("add", {Value("f")});
  t.call("add", {Value("plain")});
  EXPECT_EQ(vec("T.errorTimeDerivative", 0), Vector(Eigen::Vector3d(7.0, 0.0, 0.0)));
  std::string message;
  EXPECT_EQ(codeOf([&] { t.call("setWithDerivative", {Value(true)}); }, &message),
            ErrorCode::NotFound);
  EXPECT_NE(message.find("feature plain has no errordot"), std::string::npos) << message;
  EXPECT_FALSE(t.call("getWithDerivative", {}).asBool());
  t.call("remove", {Value("plain")});
  t.call("setWithDerivative", {Value(true)});
  EXPECT_EQ(codeOf([&] { t.call("add", {Value("plain")}); }, &message), ErrorCode::NotFound);
  EXPECT_NE(message.find("errordot (vector, the task has feed-forward)"), std::string::npos)
      << message;
}

TEST_F(TaskTest, AnAdaptiveGainPluggedIntoControlGain) {
  stackTwo();
  Entity& g = create("GainAdaptive", "G");
  g.call("set", {Value(4.0), Value(1.0), Value(6.0)});
  pool_.plug("T.error", "G.error");
  pool_.plug("G.gain", "T.controlGain");
  Vector e(5);
  e << e1_, e2_;
  // Independent of the entity: a = g0 - ginf, b = slope / a, c = ginf.
  const double gain = 3.0 * std::exp(-2.0 * e.norm()) + 1.0;
  const Vector task = vec("T.task", 0);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(task[i], -gain * e[i], 1e-15) << i;
}

TEST_F(TaskTest, AClosedLoopDecaysExponentially) {
  // x_{k+1} = x_k + dt J^+ task_k with e = J x - r: since J J^+ = I, e_{k+1} = (1 - g dt) e_k,
  // which is exp(-g t) up to the discretisation error.
  const Matrix J = randomMatrix(rng_, 2, 3);
  const Vector r = randomVector(rng_, 2);
  Vector x = randomVector(rng_, 3);
  pool_.add(std::make_unique<LinearFeature>("lin"));
  pool_.signal("lin.J").setValue(Value(J));
  pool_.signal("lin.r").setValue(Value(r));
  pool_.signal("lin.x").setValue(Value(x));
  Entity& t = create("Task", "T");
  t.call("add", {Value("lin")});
  const double gain = 3.0, dt = 1e-3;
  pool_.signal("T.controlGain").setValue(Value(gain));
  const Matrix pinv = J.transpose() * (J * J.transpose()).inverse();
  const Vector e0 = J * x - r;
  for (Time k = 0; k < 1000; ++k) {
    const Vector e = vec("T.error", k);
    const double exact = std::pow(1.0 - gain * dt, static_cast<double>(k));
    ASSERT_LT((e - exact * e0).norm(), 1e-12 * e0.norm()) << k;
    const double time = static_cast<double>(k) * dt;
    // (1 - g dt)^k = exp(-g t - k (g dt)^2 / 2 - ...): within exp(-g t) g t (g dt) / 2.
    const double bound = std::exp(-gain * time) * gain * time * gain * dt * 0.5 * 1.01 + 1e-12;
    ASSERT_LT(std::abs(e.norm() / e0.norm() - std::exp(-gain * time)), bound) << k;
    x += dt * pinv * vec("T.task", k);
    pool_.signal("lin.x").setValue(Value(x));
  }
  EXPECT_LT(vec("T.error", 1000).norm(), 0.06 * e0.norm());  // exp(-3) = 0.0498
}

TEST_F(TaskTest, FeaturesAddedRemovedAndClearedAtRunTime) {
  stackTwo();
  constant("f3", Vector::Constant(1, 9.0), Matrix::Constant(1, 4, 2.0), Vector::Zero(1));
  Entity& t = pool_.entity("T");
  Scheduler s(pool_);
  s.addSignal("T.task");
  s.addSignal("T.jacobian");
  s.compile();
  ASSERT_TRUE(s.tick(0, 1e-3)) << s.fault();
  t.call("add", {Value("f3")});
  EXPECT_FALSE(s.tick(1, 1e-3)) << "adding plugs through the pool: the schedule is stale";
  s.compile();
  ASSERT_TRUE(s.tick(1, 1e-3)) << s.fault();
  EXPECT_EQ(pool_.signal("T.task").peek().asVector().size(), 6);
  EXPECT_EQ(pool_.signal("T.task").peek().asVector()[5], -9.0);
  t.call("remove", {Value("f1")});
  ASSERT_TRUE(s.tick(2, 1e-3)) << s.fault();
  Vector e(4);
  e << e2_, 9.0;
  EXPECT_EQ(pool_.signal("T.task").peek().asVector(), Vector(-e));
  EXPECT_EQ(pool_.signal("T.jacobian").peek().asMatrix().rows(), 4);
  EXPECT_EQ(pool_.signal("T.error_f1").status(), SignalStatus::Unplugged) << "kept, unplugged";
  t.call("add", {Value("f1")});
  s.compile();
  ASSERT_TRUE(s.tick(3, 1e-3)) << s.fault();
  EXPECT_EQ(t.call("list", {}), Value(ValueList{Value("f2"), Value("f3"), Value("f1")}));
  EXPECT_EQ(pool_.signal("T.error").peek().asVector().tail(2), e1_);
  t.call("clear", {});
  ASSERT_TRUE(s.tick(4, 1e-3)) << s.fault();
  EXPECT_EQ(pool_.signal("T.task").peek().asVector().size(), 0);
  EXPECT_EQ(pool_.signal("T.jacobian").peek().asMatrix().size(), 0);
  EXPECT_EQ(t.call("list", {}), Value(ValueList{}));
}

TEST_F(TaskTest, RefusesWhatIsNotAFeatureNamingIt) {
  stackTwo();
  Entity& t = pool_.entity("T");
  create("GainAdaptive", "G");
  std::string m;
  EXPECT_EQ(codeOf([&] { t.call("add", {Value("f1")}); }, &m), ErrorCode::AlreadyExists);
  EXPECT_NE(m.find("command T.add: feature f1 is stacked already"), std::string::npos) << m;
  EXPECT_EQ(codeOf([&] { t.call("add", {Value("nobody")}); }, &m), ErrorCode::NotFound);
  EXPECT_NE(m.find("no feature entity named 'nobody'"), std::string::npos) << m;
  EXPECT_EQ(codeOf([&] { t.call("add", {Value("G")}); }, &m), ErrorCode::NotFound);
  EXPECT_NE(m.find("G (GainAdaptive) is not a feature"), std::string::npos) << m;
  EXPECT_EQ(codeOf([&] { t.call("remove", {Value("G")}); }, &m), ErrorCode::NotFound);
  EXPECT_NE(m.find("feature G is not stacked (features: f1, f2)"), std::string::npos) << m;
  EXPECT_EQ(codeOf([&] { t.call("add", {Value("T")}); }, &m), ErrorCode::Cycle);
  // A task is itself shaped like a feature; one that reads T cannot be stacked in T.
  Entity& u = create("Task", "U");
  u.call("add", {Value("T")});
  EXPECT_EQ(codeOf([&] { t.call("add", {Value("U")}); }, &m), ErrorCode::Cycle);
  EXPECT_NE(m.find("would close a cycle"), std::string::npos) << m;
  EXPECT_EQ(t.call("list", {}), Value(ValueList{Value("f1"), Value("f2")})) << "unchanged";
}

TEST_F(TaskTest, FeaturesChangingSizeAreRestackedAndInconsistentOnesFault) {
  stackTwo();
  auto& f1 = static_cast<ConstantFeature&>(pool_.entity("f1"));
  EXPECT_EQ(vec("T.error", 0).size(), 5);
  f1.set(Vector::Ones(4), Matrix::Ones(4, 4), Vector::Zero(4));
  EXPECT_EQ(vec("T.error", 1).size(), 7);
  EXPECT_EQ(mat("T.jacobian", 1).rows(), 7);
  Scheduler s(pool_);
  s.addSignal("T.jacobian");
  s.compile();
  f1.set(Vector::Ones(4), Matrix::Ones(3, 4), Vector::Zero(4));
  EXPECT_FALSE(s.tick(2, 1e-3));
  EXPECT_STREQ(s.fault(),
               "signal T.jacobian_f1: feature f1: jacobian has 3 rows but error has size 4");
  f1.set(Vector::Ones(4), Matrix::Ones(4, 5), Vector::Zero(4));
  s.clearFault();
  EXPECT_FALSE(s.tick(3, 1e-3));
  EXPECT_STREQ(
      s.fault(),
      "signal T.jacobian_f2: feature f2: jacobian has 4 columns, expected 5 as the features "
      "before it");
}

}  // namespace
}  // namespace sot::test
