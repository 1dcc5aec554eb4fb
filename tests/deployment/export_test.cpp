#include <nlohmann/json.hpp>
#include <sot/graph.hpp>
#include <sot/json.hpp>

#include "deployment_fixture.hpp"

namespace sot::test {
namespace {

/// Every signal's status and, for constants, value: what two equal graphs share.
nlohmann::json signalsOf(const Graph& g) {
  nlohmann::json out = nlohmann::json::object();
  for (const Entity* e : g.pool.entities()) {
    for (const SignalBase* s : e->signals()) {
      nlohmann::json item = {{"status", statusName(s->status())}, {"type", typeName(s->type())}};
      if (s->status() == SignalStatus::Constant || s->status() == SignalStatus::Stored) {
        item["value"] = valueToJson(s->peek());
      }
      out[s->fullName()] = item;
    }
  }
  return out;
}

class ExportTest : public DeploymentTest, public ::testing::WithParamInterface<const char*> {};

TEST_P(ExportTest, ExportLoadsToTheSameGraphAndExportsIdentically) {
  auto original = loadSource(GetParam());
  const std::string first = exportDescriptor(*original, factory_);
  auto reloaded = loader_.loadText(first, "export.json", sourceDir());
  const std::string second = exportDescriptor(*reloaded, factory_);
  EXPECT_EQ(first, second);
  EXPECT_EQ(graphToJson(original->pool), graphToJson(reloaded->pool));
  EXPECT_EQ(signalsOf(*original), signalsOf(*reloaded));
  // And both compute the same trajectories, bit for bit.
  for (Time t = 0; t < 300; ++t) {
    ASSERT_TRUE(original->scheduler.tick(t, original->period));
    ASSERT_TRUE(reloaded->scheduler.tick(t, reloaded->period));
  }
  EXPECT_EQ(signalsOf(*original), signalsOf(*reloaded));
}

INSTANTIATE_TEST_SUITE_P(Deployments, ExportTest,
                         ::testing::Values("deploy/pendulum.json", "deploy/two_pendulums.json"));

TEST_F(DeploymentTest, ExportIsAFlatDescriptorThatValidates) {
  auto g = loadSource("deploy/two_pendulums.json");
  const nlohmann::json j = nlohmann::json::parse(exportDescriptor(*g, factory_));
  for (const char* key : {"include", "robot", "templates", "instances", "commands"}) {
    EXPECT_FALSE(j.contains(key)) << key;
  }
  EXPECT_EQ(j["plugins"], nlohmann::json::array({"tutorial"}));
  EXPECT_EQ(j["entities"].size(), 4u);
  EXPECT_EQ(j["plugs"].size(), 4u);
  // Defaults a fresh entity has are not repeated; what the descriptor set is.
  EXPECT_FALSE(j["set"].contains("robot.force"));
  EXPECT_TRUE(j["set"].contains("robot_controller.gain"));
}

TEST_F(DeploymentTest, ExportFollowsLiveChanges) {
  auto g = loadSource("deploy/pendulum.json");
  g->pool.entity("robot").call("setCartMass", {2.5});
  g->pool.signal("controller.gain").setValue(Value(Vector(Eigen::Vector4d(1, 2, 3, 4))));
  for (Time t = 0; t < 10; ++t) ASSERT_TRUE(g->scheduler.tick(t, g->period));
  const nlohmann::json j = nlohmann::json::parse(exportDescriptor(*g, factory_));
  EXPECT_EQ(j["entities"][0]["params"]["cart_mass"], 2.5);
  EXPECT_EQ(j["set"]["controller.gain"], nlohmann::json::array({1.0, 2.0, 3.0, 4.0}));
  // The pendulum resumes where it is.
  EXPECT_EQ(j["entities"][0]["params"]["state"], valueToJson(g->pool.signal("robot.state").peek()));
}

TEST_F(DeploymentTest, MergeReplacesAddsAndRemoves) {
  auto g = loadSource("deploy/two_pendulums.json");
  const std::string base = exportDescriptor(*g, factory_);
  const std::string merged = mergeDescriptors(base, R"({
    "remove": ["heavy"],
    "entities": [{"name": "robot", "type": "InvertedPendulum", "params": {"length": 2.0}},
                 {"name": "probe", "type": "FeedbackController"}],
    "plugs": [{"from": "robot.state", "to": "probe.state"}],
    "set": {"robot_controller.gain": [0, 0, 0, 0]}
  })",
                                              "patch.json");
  auto m = loader_.loadText(merged, "merged.json", sourceDir());
  EXPECT_EQ(m->pool.find("heavy"), nullptr);
  EXPECT_NE(m->pool.find("heavy_controller"), nullptr);  // only what names heavy goes with it
  EXPECT_EQ(m->pool.entity("robot").call("getPendulumLength", {}).asDouble(), 2.0);
  EXPECT_EQ(m->pool.signal("probe.state").status(), SignalStatus::Plugged);
  EXPECT_EQ(m->pool.signal("robot_controller.gain").peek().asVector(), Vector::Zero(4));
}

TEST_F(DeploymentTest, MergeRefusesUnknownPatchKeysWithTheirPlace) {
  try {
    mergeDescriptors(R"({"name": "x"})", "{\n  \"entitys\": []\n}", "patch.json");
    FAIL() << "merged";
  } catch (const DeploymentError& e) {
    ASSERT_EQ(e.diagnostics().size(), 1u);
    EXPECT_EQ(e.diagnostics()[0].text().rfind("patch.json:2:3: /entitys: unknown key", 0), 0u)
        << e.what();
  }
}

}  // namespace
}  // namespace sot::test
