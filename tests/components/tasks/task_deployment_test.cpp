// Tasks in descriptors: `features` resolved once every entity exists, managed plugs left out of
// exports, the export reloading to the same graph and the same text.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>

#include "test_features.hpp"

SOT_PLUGIN_DECLARE(tasks);

namespace sot::test {
namespace {

SOT_PLUGIN(testfeatures) {
  registry.add<ConstantFeature>("TestFeature", "Constant error, jacobian and errordot",
                                ConstantFeature::schema());
  registry.add(
      "TestFeatureNoDot", "Constant error and jacobian, no errordot",
      [](const std::string& name) -> std::unique_ptr<Entity> {
        return std::make_unique<ConstantFeature>(name, false);
      },
      ConstantFeature::schema());
}

const char* const kDescriptor = R"({
  "name": "tasks", "period": 0.001, "plugins": ["tasks", "testfeatures"],
  "entities": [
    {"name": "T", "type": "Task", "params": {"features": ["f2", "f1"], "feedforward": true}},
    {"name": "f1", "type": "TestFeature",
     "params": {"error": [1, 2], "jacobian": [[1, 0, 0], [0, 1, 0]], "errordot": [0.5, 0.25]}},
    {"name": "f2", "type": "TestFeature",
     "params": {"error": [3], "jacobian": [[0, 0, 1]], "errordot": [1]}},
    {"name": "f3", "type": "TestFeature",
     "params": {"error": [-1], "jacobian": [[1, 1, 1]], "errordot": [0]}},
    {"name": "G", "type": "GainAdaptive", "params": {"g0": 2, "ginf": 0.5, "slope": 3}},
    {"name": "U", "type": "TaskUnilateral", "params": {"features": ["f1"]}},
    {"name": "empty", "type": "Task"}],
  "plugs": [{"from": "T.error", "to": "G.error"}, {"from": "G.gain", "to": "T.controlGain"}],
  "set": {"U.positionInf": [0, 0]},
  "commands": [{"entity": "T", "command": "add", "args": ["f3"]}],
  "evaluate": ["T.task", "U.taskMin"]
})";

class TaskDeploymentTest : public ::testing::Test {
 protected:
  TaskDeploymentTest() {
    plugins_.addStatic("tasks", &sot_plugin_register_tasks);
    plugins_.addStatic("testfeatures", &sot_plugin_register_testfeatures);
  }

  std::unique_ptr<Graph> load(const std::string& text) {
    return loader_.loadText(text, "tasks.json", "/tmp");
  }

  /// The diagnostics of a descriptor that must fail.
  std::vector<Diagnostic> errorsOf(const std::string& text) {
    try {
      load(text);
    } catch (const DeploymentError& e) {
      return e.diagnostics();
    }
    ADD_FAILURE() << "loaded";
    return {};
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_, DeploymentOptions{"/tmp"}};
};

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  text.replace(text.find(from), from.size(), to);
  return text;
}

TEST_F(TaskDeploymentTest, FeaturesNamedInParamsArePluggedAndStackedInOrder) {
  auto g = load(kDescriptor);
  Entity& t = g->pool.entity("T");
  EXPECT_EQ(t.call("list", {}), Value(ValueList{Value("f2"), Value("f1"), Value("f3")}));
  EXPECT_EQ(g->pool.signal("T.error_f1").source(), &g->pool.signal("f1.error"));
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  const Eigen::Vector4d e(3, 1, 2, -1), d(1, 0.5, 0.25, 0);
  const double gain = 1.5 * std::exp(-2.0 * e.norm()) + 0.5;
  const Vector task = g->pool.signal("T.task").peek().asVector();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(task[i], -gain * e[i] - d[i], 1e-15) << i;
  EXPECT_EQ(g->pool.signal("U.taskMin").peek().asVector(), Vector(Eigen::Vector2d(-1, -2)));
  EXPECT_EQ(g->pool.entity("empty").call("list", {}), Value(ValueList{}));
}

TEST_F(TaskDeploymentTest, AnExportKeepsFeaturesInParamsAndReloadsToTheSameText) {
  auto g = load(kDescriptor);
  const std::string text = exportDescriptor(*g, factory_);
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_EQ(j["plugs"].size(), 2u) << "only the descriptor's own plugs: " << text;
  EXPECT_EQ(j["entities"][0]["params"]["features"], nlohmann::json({"f2", "f1", "f3"}));
  EXPECT_EQ(j["entities"][0]["params"]["feedforward"], true);
  EXPECT_FALSE(j.contains("commands"));
  auto again = load(text);
  EXPECT_EQ(exportDescriptor(*again, factory_), text);
  ASSERT_TRUE(g->scheduler.tick(0, g->period));
  ASSERT_TRUE(again->scheduler.tick(0, again->period));
  EXPECT_EQ(again->pool.signal("T.task").peek(), g->pool.signal("T.task").peek());
  EXPECT_EQ(again->pool.signal("U.taskMin").peek(), g->pool.signal("U.taskMin").peek());
}

TEST_F(TaskDeploymentTest, AMissingFeatureIsReportedAtTheTasksParams) {
  const auto d = errorsOf(replaced(kDescriptor, R"(["f2", "f1"])", R"(["f2", "nobody"])"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/entities/0/params");
  EXPECT_NE(d[0].message.find("\"T\" (Task): no feature entity named 'nobody'"), std::string::npos)
      << d[0].message;
}

TEST_F(TaskDeploymentTest, FeedForwardRefusesAFeatureWithoutErrordot) {
  const auto d = errorsOf(replaced(kDescriptor, R"("name": "f2", "type": "TestFeature")",
                                   R"("name": "f2", "type": "TestFeatureNoDot")"));
  ASSERT_EQ(d.size(), 1u);
  EXPECT_EQ(d[0].pointer, "/entities/0/params");
  EXPECT_NE(d[0].message.find("f2 (TestFeatureNoDot) is not a feature"), std::string::npos)
      << d[0].message;
}

}  // namespace
}  // namespace sot::test
