#include <nlohmann/json.hpp>
#include <sot/live_deployment.hpp>
#include <thread>

#include "deployment_fixture.hpp"
#include "pendulum_model.hpp"

namespace sot::test {
namespace {

class LiveTest : public DeploymentTest {
 protected:
  void SetUp() override {
    runtime_ = std::make_unique<Runtime>(loadSource("deploy/pendulum.json"));
    live_ = std::make_unique<LiveDeployment>(*runtime_, loader_, factory_);
  }
  void TearDown() override { runtime_->stop(); }

  Vector read(const std::string& signal) {
    return runtime_->execute([&](Graph& g) { return g.pool.signal(signal).peek().asVector(); });
  }
  void waitForTicks(std::int64_t n) {
    const std::int64_t target = runtime_->status().tick + n;
    while (runtime_->status().tick < target)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  std::unique_ptr<Runtime> runtime_;
  std::unique_ptr<LiveDeployment> live_;
};

TEST_F(LiveTest, APatchAppliedWhilePausedKeepsTheStateOfWhatItDoesNotName) {
  runtime_->start();
  waitForTicks(50);
  ASSERT_TRUE(runtime_->pause());
  while (runtime_->status().state != RunState::Paused)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::int64_t tick = runtime_->status().tick;
  const Vector before = read("robot.state");
  live_->apply(R"({"set": {"controller.gain": [-4, -60, -7, -17]}})", "patch.json", dir_);
  EXPECT_EQ(runtime_->status().tick, tick);
  EXPECT_EQ(read("robot.state"), before);  // carried over, bit for bit
  EXPECT_EQ(read("controller.gain"), Vector(Eigen::Vector4d(-4, -60, -7, -17)));
  runtime_->step(1);
  const tutorial::State x(before);
  const double force = -Eigen::Vector4d(-4, -60, -7, -17).dot(x);
  const tutorial::State expected =
      tutorial::pendulumStep(tutorial::PendulumParameters{}, x, force, 0.001);
  EXPECT_LT((read("robot.state") - Vector(expected)).lpNorm<Eigen::Infinity>(), 1e-15);
}

TEST_F(LiveTest, AReplacedEntityStartsAfresh) {
  ASSERT_TRUE(runtime_->runBatch(100));
  live_->apply(R"({"entities": [{"name": "robot", "type": "InvertedPendulum",
                                 "params": {"state": [0, 0.05, 0, 0]}}]})",
               "patch.json", dir_);
  EXPECT_EQ(read("robot.state"), Vector(Eigen::Vector4d(0, 0.05, 0, 0)));
  EXPECT_EQ(runtime_->execute([](Graph& g) { return g.pool.signal("robot.force").status(); }),
            SignalStatus::Plugged);
}

TEST_F(LiveTest, AFailedPatchChangesNothing) {
  runtime_->start();
  waitForTicks(20);
  ASSERT_TRUE(runtime_->pause());
  while (runtime_->status().state != RunState::Paused)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  const std::string before = live_->exportDescriptor();
  try {
    live_->apply("{\n  \"plugs\": [{\"from\": \"robot.state\", \"to\": \"nobody.in\"}]\n}",
                 "patch.json", dir_);
    FAIL() << "applied";
  } catch (const DeploymentError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u) << e.what();
    EXPECT_NE(e.diagnostics()[0].message.find("unknown entity \"nobody\""), std::string::npos);
  }
  EXPECT_THROW(live_->apply("{\n  \"entitys\": []\n}", "patch.json", dir_), DeploymentError);
  EXPECT_EQ(live_->exportDescriptor(), before);
}

TEST_F(LiveTest, LoadsAWholeDeploymentWhileRunning) {
  runtime_->start();
  waitForTicks(20);
  std::ifstream in(sourceDir() + "/deploy/two_pendulums.json");
  std::stringstream text;
  text << in.rdbuf();
  live_->load(text.str(), "two_pendulums.json", sourceDir() + "/deploy");
  EXPECT_EQ(runtime_->execute([](Graph& g) { return g.name; }), "two_pendulums");
  const std::int64_t after = runtime_->status().tick;
  waitForTicks(20);
  EXPECT_GE(runtime_->status().tick, after + 20);
  EXPECT_FALSE(runtime_->status().faulted);
  EXPECT_EQ(read("heavy_controller.gain").size(), 4);
}

TEST_F(DeploymentTest, CarryOverCopiesStoredOutputsOfKeptEntitiesOnly) {
  auto running = loadSource("deploy/pendulum.json");
  for (Time t = 0; t < 100; ++t) ASSERT_TRUE(running->scheduler.tick(t, running->period));
  const Vector state = running->pool.signal("robot.state").peek().asVector();
  auto fresh = loadSource("deploy/pendulum.json");
  EXPECT_EQ(carryOverState(*running, *fresh, {"robot"}), 0u);
  EXPECT_EQ(fresh->pool.signal("robot.state").peek().asVector(),
            Vector(Eigen::Vector4d(0, 0.1, 0, 0)));
  EXPECT_EQ(carryOverState(*running, *fresh, {}), 1u);
  EXPECT_EQ(fresh->pool.signal("robot.state").peek().asVector(), state);
  EXPECT_EQ(fresh->pool.signal("robot.state").time(), 99);
}

}  // namespace
}  // namespace sot::test
