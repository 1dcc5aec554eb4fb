#include <gtest/gtest.h>

#include <sot/error.hpp>
#include <sot/plugin.hpp>
#include <sot/pool.hpp>
#include <sot/scheduler.hpp>

#include "inverted_pendulum.hpp"
#include "pendulum_model.hpp"

SOT_PLUGIN_DECLARE(tutorial);

namespace sot::tutorial {
namespace {

class Tutorial : public ::testing::Test {
 protected:
  void SetUp() override {
    registerPlugin(factory_, "tutorial", &sot_plugin_register_tutorial);
    ip_ = &pool_.create(factory_, "InvertedPendulum", "IP");
    k_ = &pool_.create(factory_, "FeedbackController", "K");
  }
  void closeLoop(const Eigen::RowVector4d& gain, const State& initial) {
    pool_.plug("IP.state", "K.state");
    pool_.plug("K.force", "IP.force");
    k_->call("setGain", {Value(gain)});
    ip_->signal("state").setValue(Value(initial));
  }
  State state() const { return ip_->signal("state").peek().asVector(); }

  Factory factory_;
  Pool pool_;
  Entity* ip_ = nullptr;
  Entity* k_ = nullptr;
};

TEST_F(Tutorial, TheSeedSessionListings) {
  EXPECT_EQ(ip_->displaySignals(),
            "--- <IP> signal list:\n"
            "|-- in(double) force [constant]\n"
            "`-- out(vector) state [stored]\n");
  EXPECT_EQ(ip_->help(),
            "Classical inverted pendulum dynamic model\n"
            "List of commands:\n"
            "-----------------\n"
            "  getCartMass:       Get cart mass\n"
            "  getPendulumLength: Get pendulum length\n"
            "  getPendulumMass:   Get pendulum mass\n"
            "  incr:              Integrate dynamics for time step provided as input\n"
            "  setCartMass:       Set cart mass\n"
            "  setPendulumLength: Set pendulum length\n"
            "  setPendulumMass:   Set pendulum mass\n");
}

TEST_F(Tutorial, ParameterCommands) {
  ip_->call("setCartMass", {Value(2.0)});
  ip_->call("setPendulumMass", {Value(0.5)});
  ip_->call("setPendulumLength", {Value(1.5)});
  EXPECT_EQ(ip_->call("getCartMass", {}).asDouble(), 2.0);
  EXPECT_EQ(ip_->call("getPendulumMass", {}).asDouble(), 0.5);
  EXPECT_EQ(ip_->call("getPendulumLength", {}).asDouble(), 1.5);
  try {
    ip_->call("setCartMass", {Value(-1.0)});
    FAIL();
  } catch (const Error& e) {
    EXPECT_STREQ(e.what(), "command IP.setCartMass: cart mass must be positive, got -1");
  }
  EXPECT_EQ(ip_->call("getCartMass", {}).asDouble(), 2.0);
  EXPECT_THROW(ip_->call("incr", {Value(0.0)}), Error);
}

TEST_F(Tutorial, IncrIntegratesOneStep) {
  State s0(0.1, 0.2, -0.3, 0.4);
  ip_->signal("state").setValue(Value(s0));
  ip_->signal("force").setValue(Value(1.5));
  ip_->call("incr", {Value(0.01)});
  State expected = pendulumStep(PendulumParameters{}, s0, 1.5, 0.01);
  EXPECT_EQ(state(), expected);
}

TEST_F(Tutorial, ControllerComputesMinusGainTimesState) {
  pool_.plug("IP.state", "K.state");
  State s(1, 2, 3, 4);
  ip_->signal("state").setValue(Value(s));
  k_->call("setGain", {Value(Eigen::RowVector4d(0.5, -1, 2, 0.25))});
  EXPECT_DOUBLE_EQ(pool_.signal("K.force").read(0).asDouble(), -(0.5 - 2 + 6 + 1));
  EXPECT_EQ(k_->call("getGain", {}).asVector(), Eigen::Vector4d(0.5, -1, 2, 0.25));
}

TEST_F(Tutorial, FeedbackBalancesThePendulum) {
  Linearisation lin = pendulumLinearisation(PendulumParameters{});
  closeLoop(placePoles(lin, Eigen::Vector4d(-2.0, -2.5, -3.0, -3.5)), State(0, 0.1, 0, 0));
  Scheduler scheduler(pool_);
  scheduler.compile();
  double maxTilt = 0;
  for (Time t = 0; t < 10000; ++t) {
    ASSERT_TRUE(scheduler.tick(t, 0.001)) << scheduler.fault();
    maxTilt = std::max(maxTilt, std::abs(state()(1)));
  }
  EXPECT_LT(state().cwiseAbs().maxCoeff(), 1e-3) << state().transpose();
  EXPECT_LT(maxTilt, 0.2);
}

TEST_F(Tutorial, WithoutFeedbackThePendulumFalls) {
  closeLoop(Eigen::RowVector4d::Zero(), State(0, 0.1, 0, 0));
  Scheduler scheduler(pool_);
  scheduler.compile();
  for (Time t = 0; t < 2000; ++t) ASSERT_TRUE(scheduler.tick(t, 0.001));
  EXPECT_GT(std::abs(state()(1)), 1.0);
}

TEST_F(Tutorial, GraphMatchesADirectSimulation) {
  Eigen::RowVector4d k(-5, -70, -8, -19);
  State s(0.05, 0.1, 0, 0);
  closeLoop(k, s);
  Scheduler scheduler(pool_);
  scheduler.compile();
  for (Time t = 0; t < 500; ++t) {
    ASSERT_TRUE(scheduler.tick(t, 0.002));
    s = pendulumStep(PendulumParameters{}, s, -k.dot(s), 0.002);
  }
  EXPECT_LT((state() - s).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace sot::tutorial
