#include <Eigen/Eigenvalues>
#include <algorithm>
#include <nlohmann/json.hpp>
#include <sot/graph.hpp>
#include <sot/json.hpp>
#include <sot/pool.hpp>
#include <sstream>

#include "deployment_fixture.hpp"
#include "pendulum_model.hpp"

namespace sot::test {
namespace {

using tutorial::PendulumParameters;

Vector gainOf(const Graph& g) { return g.pool.signal("controller.gain").peek().asVector(); }

TEST_F(DeploymentTest, LoadsTheTutorialDeploymentWithItsRobot) {
  auto g = loadSource("deploy/pendulum.json");
  EXPECT_EQ(g->name, "pendulum");
  EXPECT_DOUBLE_EQ(g->period, 0.001);
  ASSERT_EQ(g->pool.size(), 2u);
  EXPECT_EQ(g->pool.entity("robot").className(), "InvertedPendulum");
  EXPECT_EQ(g->pool.entity("controller").className(), "FeedbackController");
  // The robot file's posture reached the pendulum through ${robot.posture}.
  EXPECT_EQ(g->pool.signal("robot.state").peek().asVector(), Vector(Eigen::Vector4d(0, 0.1, 0, 0)));
  EXPECT_EQ(g->pool.signal("controller.state").status(), SignalStatus::Plugged);
  EXPECT_EQ(g->pool.signal("robot.force").status(), SignalStatus::Plugged);
  EXPECT_EQ(gainOf(*g).size(), 4);
}

TEST_F(DeploymentTest, TheShippedGainPlacesThePolesItPromises) {
  auto g = loadSource("deploy/pendulum.json");
  const auto lin = tutorial::pendulumLinearisation(PendulumParameters{});
  const Eigen::RowVector4d k = gainOf(*g).transpose();
  const Eigen::Matrix4d closed = lin.A - lin.B * k;
  Eigen::EigenSolver<Eigen::Matrix4d> eig(closed);
  std::vector<double> re;
  for (int i = 0; i < 4; ++i) {
    EXPECT_NEAR(eig.eigenvalues()(i).imag(), 0.0, 1e-6);
    re.push_back(eig.eigenvalues()(i).real());
  }
  std::sort(re.begin(), re.end());
  const std::vector<double> expected{-3.5, -3.0, -2.5, -2.0};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(re[i], expected[i], 1e-6);
}

TEST_F(DeploymentTest, TheLoadedGraphComputesWhatADirectSimulationComputes) {
  auto g = loadSource("deploy/pendulum.json");
  const Vector k = gainOf(*g);
  tutorial::State x(0, 0.1, 0, 0);
  for (Time t = 0; t < 2000; ++t) {
    ASSERT_TRUE(g->scheduler.tick(t, g->period)) << g->scheduler.fault();
    x = tutorial::pendulumStep(PendulumParameters{}, x, -k.dot(x), g->period);
  }
  EXPECT_LT((g->pool.signal("robot.state").peek().asVector() - x).lpNorm<Eigen::Infinity>(), 1e-12);
  EXPECT_LT(std::abs(x(1)), 0.1);
}

TEST_F(DeploymentTest, IncludesAndTemplatesExpandToTheEntitiesTheyDescribe) {
  auto g = loadSource("deploy/two_pendulums.json");
  std::vector<std::string> names;
  for (const Entity* e : g->pool.entities()) names.push_back(e->name());
  EXPECT_EQ(names,
            (std::vector<std::string>{"robot", "heavy", "robot_controller", "heavy_controller"}));
  EXPECT_EQ(g->pool.signal("heavy.force").status(), SignalStatus::Plugged);
  EXPECT_EQ(g->pool.signal("heavy_controller.gain").peek().asVector()(1), -182.85756880733945);
  for (Time t = 0; t < 5000; ++t) ASSERT_TRUE(g->scheduler.tick(t, g->period));
  // Both are balanced after 5 s: the template wired each controller to its own plant.
  EXPECT_LT(g->pool.signal("robot.state").peek().asVector().lpNorm<Eigen::Infinity>(), 0.05);
  EXPECT_LT(g->pool.signal("heavy.state").peek().asVector().lpNorm<Eigen::Infinity>(), 0.05);
}

TEST_F(DeploymentTest, ReportsEveryErrorAtOnceAndBuildsNothing) {
  const std::string path = write("bad.json", R"({
  "name": "bad",
  "period": 0,
  "plugins": ["tutorial"],
  "entities": [
    {"name": "robot", "type": "InvertedPendulum", "params": {"cart_mass": -1}},
    {"name": "k", "type": "FeedbackControler"},
    {"name": "c", "type": "FeedbackController", "nmae": 1}
  ],
  "plugs": [{"from": "c.force", "to": "robot.forc"}]
})");
  const auto d = errorsOf(path);
  EXPECT_TRUE(hasDiagnostic(d, "/period", "must be > 0, got 0")) << listed(d);
  EXPECT_TRUE(hasDiagnostic(d, "/entities/0/params/cart_mass", "must be > 0, got -1"));
  EXPECT_TRUE(hasDiagnostic(d, "/entities/1/type", "did you mean \"FeedbackController\"?"));
  EXPECT_TRUE(hasDiagnostic(d, "/entities/2/nmae", "unknown key \"nmae\" (did you mean"));
  // robot failed to build: no second error about its signals.
  EXPECT_EQ(d.size(), 4u) << listed(d);
  const auto period =
      std::find_if(d.begin(), d.end(), [](auto& x) { return x.pointer == "/period"; });
  EXPECT_EQ(period->line, 3);
  EXPECT_EQ(period->column, 3);
  EXPECT_EQ(period->text().rfind(path + ":3:3: /period: must be > 0", 0), 0u);
}

TEST_F(DeploymentTest, AFailedLoadLeavesTheProcessReadyForTheNextOne) {
  write("robots/r.json", R"({"name": "r", "plugins": ["tutorial"],
    "entities": [{"name": "robot", "type": "InvertedPendulum"}]})");
  const std::string bad = write("bad.json", R"({"name": "x", "robot": "robots/r.json",
    "entities": [{"name": "c", "type": "FeedbackController"}],
    "plugs": [{"from": "robot.state", "to": "c.state"}, {"from": "robot.state", "to": "c.force"}]})");
  EXPECT_THROW(loader_.loadFile(bad), DeploymentError);
  const std::string good = write("good.json", R"({"name": "x", "robot": "robots/r.json",
    "entities": [{"name": "c", "type": "FeedbackController"}],
    "plugs": [{"from": "robot.state", "to": "c.state"}]})");
  auto g = loader_.loadFile(good);
  EXPECT_EQ(g->pool.size(), 2u);
}

TEST_F(DeploymentTest, RelativePathsResolveBesideTheFileThenAtTheProjectRoot) {
  // A local robots/cartpole/robot.json shadows the project's one.
  write("robots/cartpole/robot.json", R"({"name": "local", "plugins": ["tutorial"],
    "entities": [{"name": "robot", "type": "InvertedPendulum", "params": {"length": 2.5}}]})");
  const std::string local =
      write("a.json", R"({"name": "a", "robot": "robots/cartpole/robot.json"})");
  EXPECT_EQ(loader_.loadFile(local)->pool.entity("robot").call("getPendulumLength", {}).asDouble(),
            2.5);
  const std::string elsewhere =
      write("sub/b.json", R"({"name": "b", "robot": "robots/cartpole/robot.json"})");
  EXPECT_EQ(
      loader_.loadFile(elsewhere)->pool.entity("robot").call("getPendulumLength", {}).asDouble(),
      1.0);
}

TEST_F(DeploymentTest, IncludeCyclesAndMissingFilesAreNamed) {
  write("a.json", R"({"include": ["b.json"]})");
  write("b.json", R"({"include": ["a.json"]})");
  const std::string top =
      write("top.json", R"({"name": "t", "include": ["a.json", "missing.json"]})");
  const auto d = errorsOf(top);
  EXPECT_TRUE(hasDiagnostic(d, "/include/0", "include cycle: a.json -> b.json -> a.json"))
      << listed(d);
  EXPECT_TRUE(hasDiagnostic(d, "/include/1", "file \"missing.json\" not found"));
}

TEST_F(DeploymentTest, ErrorsInAnIncludedFileAreReportedInThatFile) {
  const std::string inc = write("lib/part.json", R"({
  "entities": [{"name": "p", "type": "InvertedPendulum", "params": {"length": 0}}]
})");
  const std::string top =
      write("top.json", R"({"name": "t", "plugins": ["tutorial"], "include": ["lib/part.json"]})");
  const auto d = errorsOf(top);
  ASSERT_EQ(d.size(), 1u) << listed(d);
  EXPECT_EQ(d[0].file, inc);
  EXPECT_EQ(d[0].pointer, "/entities/0/params/length");
  EXPECT_EQ(d[0].line, 2);
  EXPECT_EQ(d[0].column, 69);
}

TEST_F(DeploymentTest, AComponentThatRefusesItsConfigurationIsNamed) {
  // setCartMass refuses a non-positive mass: a load-time command reports the entity.
  const std::string path = write("c.json", R"({"name": "c", "plugins": ["tutorial"],
    "entities": [{"name": "ip", "type": "InvertedPendulum"}],
    "commands": [{"entity": "ip", "command": "setCartMass", "args": [-2]}]})");
  const auto d = errorsOf(path);
  ASSERT_EQ(d.size(), 1u) << listed(d);
  EXPECT_EQ(d[0].pointer, "/commands/0");
  EXPECT_NE(d[0].message.find("ip"), std::string::npos) << d[0].message;
  EXPECT_NE(d[0].message.find("cart mass must be positive"), std::string::npos) << d[0].message;
}

TEST_F(DeploymentTest, AMissingFileIsReportedAloneWithoutFollowOnErrors) {
  const std::string top = write("top.json", R"({"name": "t", "robot": "robots/none.json",
    "entities": [{"name": "c", "type": "FeedbackController"}],
    "plugs": [{"from": "robot.state", "to": "c.state"}]})");
  const auto d = errorsOf(top);
  ASSERT_EQ(d.size(), 1u) << listed(d);
  EXPECT_EQ(d[0].pointer, "/robot");
  EXPECT_NE(d[0].message.find("not found"), std::string::npos);
}

TEST_F(DeploymentTest, AFileIncludedTwiceBringsItsContentOnce) {
  write(
      "common.json",
      R"({"plugins": ["tutorial"], "entities": [{"name": "shared", "type": "InvertedPendulum"}]})");
  write("x.json", R"({"include": ["common.json"]})");
  write("y.json", R"({"include": ["common.json"]})");
  const std::string top = write("top.json", R"({"name": "t", "include": ["x.json", "y.json"]})");
  EXPECT_EQ(loader_.loadFile(top)->pool.size(), 1u);
}

TEST_F(DeploymentTest, AnOutputSetConstantNeedsNoneOfItsInputs) {
  const std::string top = write("top.json", R"({"name": "t", "plugins": ["tutorial"],
    "entities": [{"name": "robot", "type": "InvertedPendulum"}, {"name": "c", "type": "FeedbackController"}],
    "plugs": [{"from": "c.force", "to": "robot.force"}],
    "set": {"c.force": 0.5}})");
  auto g = loader_.loadFile(top);
  ASSERT_TRUE(g->scheduler.tick(0, g->period)) << g->scheduler.fault();
  EXPECT_EQ(g->pool.signal("robot.force").peek().asDouble(), 0.5);
}

TEST_F(DeploymentTest, APeriodBelowTenMicrosecondsIsRefused) {
  const std::string top = write("top.json", "{\n  \"name\": \"t\",\n  \"period\": 1e-9\n}");
  const auto d = errorsOf(top);
  ASSERT_EQ(d.size(), 1u) << listed(d);
  EXPECT_EQ(d[0].text(),
            top + ":3:3: /period: must be at least 1e-05 s (a 100 kHz loop), got 1e-09");
}

/// Refuses a configuration that its schema alone cannot rule out.
class Refuser : public Entity {
 public:
  using Entity::Entity;

 protected:
  void configure(const Params& p) override {
    if (p.getInt("low") >= p.getInt("high"))
      throw Error(ErrorCode::InvalidArgument, "low must be below high");
  }
};

TEST_F(DeploymentTest, AnEntityThatRefusesItsParamsIsNamedWithItsType) {
  ParamSchema schema;
  schema.add("low", ParamType::Int, "lower bound").byDefault(Value(0));
  schema.add("high", ParamType::Int, "upper bound").byDefault(Value(1));
  factory_.add(
      "Refuser", "test", "refuses low >= high",
      [](const std::string& name) { return std::make_unique<Refuser>(name); }, schema);
  const std::string top = write("top.json", R"({"name": "t",
  "entities": [{"name": "ok", "type": "Refuser"},
               {"name": "r", "type": "Refuser", "params": {"low": 3, "high": 2}}]})");
  const auto d = errorsOf(top);
  ASSERT_EQ(d.size(), 1u) << listed(d);
  EXPECT_EQ(d[0].pointer, "/entities/1");
  EXPECT_EQ(d[0].message, "entity \"r\" (Refuser): low must be below high");
  // An integer param written as a number with a fraction part is refused where it stands.
  const std::string real = write("real.json", R"({"name": "t",
  "entities": [{"name": "r", "type": "Refuser", "params": {"low": 2.0}}]})");
  const auto e = errorsOf(real);
  ASSERT_EQ(e.size(), 1u) << listed(e);
  EXPECT_EQ(e[0].pointer, "/entities/0/params/low");
  EXPECT_NE(e[0].message.find("expected an integer, got the number 2.0"), std::string::npos);
}

TEST_F(DeploymentTest, EvaluatedSignalsJoinTheSchedule) {
  const std::string path = write("e.json", R"({"name": "e", "plugins": ["tutorial"],
    "entities": [{"name": "c", "type": "FeedbackController"}],
    "set": {"c.state": [1, 2, 3, 4], "c.gain": [1, 0, 0, 1]},
    "evaluate": ["c.force"]})");
  auto g = loader_.loadFile(path);
  EXPECT_EQ(g->scheduler.extraSignals(), std::vector<std::string>{"c.force"});
  ASSERT_TRUE(g->scheduler.tick(0, g->period));
  EXPECT_EQ(g->pool.signal("c.force").peek().asDouble(), -5.0);
}

TEST_F(DeploymentTest, FactoryListDocumentsParamsAsJsonSchema) {
  const nlohmann::json list = factoryToJson(factory_);
  const auto ip = std::find_if(list.begin(), list.end(),
                               [](const auto& e) { return e["type"] == "InvertedPendulum"; });
  ASSERT_NE(ip, list.end());
  const auto& cart = (*ip)["params"]["properties"]["cart_mass"];
  EXPECT_EQ(cart["type"], "number");
  EXPECT_EQ(cart["exclusiveMinimum"], 0.0);
  EXPECT_EQ(cart["default"], 1.0);
  EXPECT_FALSE(cart["description"].get<std::string>().empty());
  EXPECT_EQ((*ip)["params"]["properties"]["state"]["minItems"], 4);
  EXPECT_EQ((*ip)["params"]["additionalProperties"], false);
}

TEST_F(DeploymentTest, TheShippedSchemaIsTheOneCompiledIn) {
  std::ifstream in(sourceDir() + "/framework/schema/deployment.schema.json");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(nlohmann::json::parse(text.str()), nlohmann::json::parse(deploymentSchemaText()));
}

}  // namespace
}  // namespace sot::test
