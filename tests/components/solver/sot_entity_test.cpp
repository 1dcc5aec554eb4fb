#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sot/deployment.hpp>
#include <sot/error.hpp>
#include <sot/graph.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>

#include "test_entities.hpp"

// The SOT entity through deployments, with test-local tasks fed by constants.

SOT_PLUGIN_DECLARE(solver);
SOT_PLUGIN_DECLARE(solvertest);

namespace sot::solver::test {
namespace {

class SotTest : public ::testing::Test {
 protected:
  SotTest() {
    plugins_.addStatic("solver", &sot_plugin_register_solver);
    plugins_.addStatic("solvertest", &sot_plugin_register_solvertest);
  }

  /// Three unknowns; t1: x0 = 0.5; t2: x0 + x1 = 2, x2 = -1; t3: x0 = 3 (conflicts with t1).
  std::unique_ptr<Graph> load(const std::string& sotParams, const std::string& extra = "") {
    const std::string text = R"({"name": "s", "plugins": ["solver", "solvertest"],
      "entities": [
        {"name": "t1", "type": "TestTask"}, {"name": "t2", "type": "TestTask"},
        {"name": "t3", "type": "TestTask"},
        {"name": "sot", "type": "SOT", "params": )" +
                             sotParams + R"(}],
      "set": {"t1.J": [[1, 0, 0]], "t1.b": [0.5],
              "t2.J": [[1, 1, 0], [0, 0, 1]], "t2.b": [2, -1],
              "t3.J": [[1, 0, 0]], "t3.b": [3]},
      "evaluate": ["sot.control", "sot.residuals", "sot.ranks", "sot.status"])" +
                             extra + "}";
    return loader_.loadText(text, "s.json", "");
  }

  static Vector tick(Graph& g, Time t) {
    EXPECT_TRUE(g.scheduler.tick(t, g.period)) << g.scheduler.fault();
    return g.pool.signal("sot.control").peek().asVector();
  }

  static std::vector<std::string> names(Entity& sot) {
    std::vector<std::string> out;
    const Value list = sot.call("list", {});
    for (const Value& v : list.asList()) out.push_back(v.asString());
    return out;
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_};
};

TEST_F(SotTest, TheStackParamIsSolvedInPriorityOrder) {
  auto g = load(R"({"dimension": 3, "stack": ["t1", "t2"]})");
  const Vector u = tick(*g, 0);
  EXPECT_LT((u - Vector(Eigen::Vector3d(0.5, 1.5, -1.0))).norm(), 1e-12);
  EXPECT_EQ(g->pool.signal("sot.residuals").peek().asVector().size(), 2);
  EXPECT_LT(g->pool.signal("sot.residuals").peek().asVector().norm(), 1e-12);
  EXPECT_EQ(g->pool.signal("sot.ranks").peek().asVector(), Vector(Eigen::Vector2d(1, 2)));
  EXPECT_EQ(g->pool.signal("sot.status").peek().asInt(), 0);
  // The SOT's plugs are its own: listed in the graph, left to the params in an export.
  bool listed = false;
  for (const auto& e : graphEdges(g->pool))
    listed |= e.from == "t1.jacobian" && e.to == "sot.jacobian:t1";
  EXPECT_TRUE(listed);
  EXPECT_TRUE(g->pool.signal("sot.task:t2").managed());
}

TEST_F(SotTest, TheReportsAreWrittenWithEverySolve) {
  // Only the control is scheduled: the reports must be current without being read, so that a
  // subscription (which computes nothing) streams them.
  auto g = loader_.loadText(R"({"name": "s", "plugins": ["solver", "solvertest"],
    "entities": [{"name": "t1", "type": "TestTask"}, {"name": "t3", "type": "TestTask"},
                 {"name": "sot", "type": "SOT", "params": {"dimension": 3, "stack": ["t1", "t3"]}}],
    "set": {"t1.J": [[1, 0, 0]], "t1.b": [0.5], "t3.J": [[1, 0, 0]], "t3.b": [3]},
    "evaluate": ["sot.control"]})",
                            "s.json", "");
  tick(*g, 7);
  for (const char* name : {"sot.residuals", "sot.ranks", "sot.active", "sot.status"}) {
    EXPECT_EQ(g->pool.signal(name).time(), 7) << name;
  }
  // t3 (x0 = 3) conflicts with t1 (x0 = 0.5) and is left 2.5 away, rank 0, not met.
  EXPECT_EQ(g->pool.signal("sot.residuals").peek().asVector(), Vector(Eigen::Vector2d(0, 2.5)));
  EXPECT_EQ(g->pool.signal("sot.ranks").peek().asVector(), Vector(Eigen::Vector2d(1, 0)));
  EXPECT_EQ(g->pool.signal("sot.status").peek().asInt(), 1);
}

TEST_F(SotTest, CommandsEditTheStack) {
  auto g = load(R"({"dimension": 3})");
  Entity& sot = g->pool.entity("sot");
  EXPECT_TRUE(names(sot).empty());
  EXPECT_LT(tick(*g, 0).norm(), 1e-15);  // no task: the least-norm control
  sot.call("push", {Value("t1")});
  sot.call("push", {Value("t2")});
  sot.call("push", {Value("t3")});
  EXPECT_EQ(names(sot), (std::vector<std::string>{"t1", "t2", "t3"}));
  EXPECT_NEAR(tick(*g, 1)(0), 0.5, 1e-12);  // t1 wins over t3
  EXPECT_NEAR(g->pool.signal("sot.residuals").peek().asVector()(2), 2.5, 1e-12);
  EXPECT_EQ(g->pool.signal("sot.status").peek().asInt() & 1, 1);  // a task not met
  sot.call("up", {Value("t3")});
  sot.call("up", {Value("t3")});
  sot.call("up", {Value("t3")});  // already first: nothing
  EXPECT_EQ(names(sot), (std::vector<std::string>{"t3", "t1", "t2"}));
  EXPECT_NEAR(tick(*g, 2)(0), 3.0, 1e-12);
  sot.call("down", {Value("t3")});
  EXPECT_EQ(names(sot), (std::vector<std::string>{"t1", "t3", "t2"}));
  sot.call("remove", {Value("t1")});
  EXPECT_EQ(names(sot), (std::vector<std::string>{"t3", "t2"}));
  EXPECT_EQ(sot.findSignal("jacobian:t1"), nullptr);
  const Vector u = tick(*g, 3);
  EXPECT_LT((u - Vector(Eigen::Vector3d(3.0, -1.0, -1.0))).norm(), 1e-12);
  sot.call("clear", {});
  EXPECT_TRUE(names(sot).empty());
  EXPECT_LT(tick(*g, 4).norm(), 1e-15);
}

TEST_F(SotTest, ItDescribesItselfAsASolverForClients) {
  auto g = load(R"({"dimension": 3, "stack": ["t1", "t2", "t3"]})");
  Entity& sot = g->pool.entity("sot");
  const Metadata& m = sot.metadata();
  ASSERT_TRUE(m.hasRole("solver"));
  EXPECT_EQ(m.property("accepts"), "task");
  for (const char* use : {"list", "push", "remove", "up", "down"}) {
    const std::string name = m.property(std::string(use) + "_command");
    ASSERT_EQ(sot.commands().count(name), 1u) << use;
    EXPECT_EQ(sot.commands().at(name).readOnly(), name == "list") << name;
  }
  EXPECT_TRUE(sot.commands().at("display").readOnly());
  tick(*g, 0);
  // A level report has one value per task of the list; t1 and t3 conflict: bit 0 is set.
  std::vector<std::string> labels;
  for (const SignalBase* s : sot.signals()) {
    if (!s->metadata().hasRole("level_report")) continue;
    labels.push_back(s->metadata().property("label"));
    EXPECT_EQ(s->peek().asVector().size(), 3) << s->name();
  }
  EXPECT_EQ(labels, (std::vector<std::string>{"residual", "rank", "active"}));
  const SignalBase& status = sot.signal("status");
  ASSERT_TRUE(status.metadata().hasRole("bitfield"));
  EXPECT_EQ(status.peek().asInt(), 1);
  EXPECT_EQ(status.metadata().property("bit0"), "a task is not met");
  EXPECT_EQ(status.metadata().property("clear"), "every task met");
  EXPECT_TRUE(sot.signal("limitsActive").metadata().hasRole("report"));
}

TEST_F(SotTest, CommandErrorsNameTheTask) {
  auto g = load(R"({"dimension": 3, "stack": ["t1"]})");
  Entity& sot = g->pool.entity("sot");
  auto message = [&](const char* command, const char* task) {
    try {
      sot.call(command, {Value(task)});
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_EQ(message("push", "t1"), "command sot.push: task t1 is already in the stack");
  EXPECT_EQ(message("push", "nobody"), "command sot.push: no entity named 'nobody'");
  EXPECT_EQ(message("remove", "t2"), "command sot.remove: task t2 is not in the stack (stack: t1)");
  EXPECT_NE(message("push", "sot").find("it has no output 'jacobian'"), std::string::npos);
  EXPECT_EQ(names(sot), (std::vector<std::string>{"t1"}));
  // A descriptor naming an unknown task fails at the SOT's params.
  EXPECT_THROW(load(R"({"dimension": 3, "stack": ["t1", "t9"]})"), DeploymentError);
}

TEST_F(SotTest, AnInequalityTaskBoundsTheLevelsBelow) {
  auto g = loader_.loadText(R"({"name": "s", "plugins": ["solver", "solvertest"],
      "entities": [{"name": "box", "type": "TestBounds"}, {"name": "t3", "type": "TestTask"},
        {"name": "sot", "type": "SOT", "params": {"dimension": 2, "stack": ["box", "t3"]}}],
      "set": {"box.J": [[1, 1]], "box.lo": [-0.2], "box.hi": [0.2],
              "t3.J": [[1, 0], [0, 1]], "t3.b": [1, 0]},
      "evaluate": ["sot.control", "sot.active", "sot.residuals"]})",
                            "s.json", "");
  const Vector u = tick(*g, 0);
  EXPECT_NEAR(u.sum(), 0.2, 1e-12);  // at the bound
  // Below it, the closest to (1, 0) on x0 + x1 = 0.2: (0.6, -0.4).
  EXPECT_LT((u - Vector(Eigen::Vector2d(0.6, -0.4))).norm(), 1e-12);
  EXPECT_EQ(g->pool.signal("sot.active").peek().asVector(), Vector(Eigen::Vector2d(1, 0)));
  EXPECT_TRUE(g->pool.signal("sot.jacobian:box").managed());
  EXPECT_NE(g->pool.entity("sot").findSignal("taskMax:box"), nullptr);
}

TEST_F(SotTest, WrongSizesFailTheTickNamingTheTask) {
  auto g = load(R"({"dimension": 3, "stack": ["t1", "t2"]})");
  g->pool.signal("t2.J").setValue(Value(Matrix(Matrix::Ones(2, 4))));
  EXPECT_FALSE(g->scheduler.tick(0, g->period));
  EXPECT_STREQ(g->scheduler.fault(),
               "signal sot.control: task t2: jacobian has 4 columns, expected 3 (the SOT's "
               "dimension)");
  g->scheduler.clearFault();
  g->pool.signal("t2.J").setValue(Value(Matrix(Matrix::Ones(3, 3))));
  EXPECT_FALSE(g->scheduler.tick(1, g->period));
  EXPECT_STREQ(g->scheduler.fault(),
               "signal sot.control: task t2: jacobian has 3 rows but task has size 2");
  g->scheduler.clearFault();
  g->pool.signal("t2.J").setValue(Value(Matrix(Matrix::Ones(2, 3))));
  EXPECT_TRUE(g->scheduler.tick(2, g->period)) << g->scheduler.fault();
}

TEST_F(SotTest, ANonFiniteJacobianEntryFailsTheTickAndAHugeFiniteOneDoesNot) {
  auto g = load(R"({"dimension": 3, "stack": ["t1", "t2"]})");
  Time t = 0;
  for (int kind = 0; kind < 3; ++kind) {
    for (int k = 0; k < 6; ++k) {
      g->pool.signal("t2.corrupt").setValue(Value(Vector(Eigen::Vector3d(k % 2, k / 2, kind))));
      EXPECT_FALSE(g->scheduler.tick(t++, g->period)) << "entry " << k << ", kind " << kind;
      EXPECT_STREQ(g->scheduler.fault(), "signal sot.control: task t2: jacobian is not finite");
      g->scheduler.clearFault();
    }
  }
  // Entries whose plain sum overflows are still finite.
  g->pool.signal("t2.corrupt").setValue(Value(Vector()));
  Matrix huge = Matrix::Constant(2, 3, 1e308);
  huge(1, 2) = -1e308;
  g->pool.signal("t2.J").setValue(Value(huge));
  EXPECT_TRUE(g->scheduler.tick(t, g->period)) << g->scheduler.fault();
}

TEST_F(SotTest, ADeletedTaskIsReportedAtCompile) {
  auto g = load(R"({"dimension": 3, "stack": ["t1", "t2"]})");
  g->pool.remove("t2");
  try {
    g->scheduler.compile();
    FAIL() << "compiled";
  } catch (const Error& e) {
    EXPECT_EQ(e.code(), ErrorCode::NotPlugged);
    EXPECT_NE(std::string(e.what()).find("sot.jacobian:t2"), std::string::npos) << e.what();
  }
  g->pool.entity("sot").call("remove", {Value("t2")});
  g->scheduler.compile();
  EXPECT_NEAR(tick(*g, 0)(0), 0.5, 1e-12);
}

TEST_F(SotTest, AnExportReloadsTheStack) {
  auto g = load(R"({"dimension": 3, "stack": ["t1"]})",
                R"(, "commands": [{"entity": "sot", "command": "push", "args": ["t2"]},
                                  {"entity": "sot", "command": "push", "args": ["t3"]},
                                  {"entity": "sot", "command": "up", "args": ["t3"]}])");
  const Vector u = tick(*g, 0);
  const std::string text = exportDescriptor(*g, factory_);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_FALSE(j.contains("plugs")) << text;
  EXPECT_FALSE(j.contains("commands"));
  auto again = loader_.loadText(text, "export.json", "");
  EXPECT_EQ(names(again->pool.entity("sot")), (std::vector<std::string>{"t1", "t3", "t2"}));
  EXPECT_EQ(tick(*again, 0), u);
  EXPECT_EQ(exportDescriptor(*again, factory_), text);
}

TEST_F(SotTest, Q0IsFollowedInWhatTheTasksLeaveAndSelectionLocksColumns) {
  auto g = load(R"({"dimension": 3, "stack": ["t1"]})");
  g->pool.signal("sot.q0").setValue(Value(Vector(Eigen::Vector3d(7, 8, 9))));
  EXPECT_LT((tick(*g, 0) - Vector(Eigen::Vector3d(0.5, 8, 9))).norm(), 1e-12);
  auto locked = load(R"({"dimension": 3, "stack": ["t2"], "control_selection": "101"})");
  const Vector u = tick(*locked, 0);
  EXPECT_EQ(u(1), 0.0);
  EXPECT_LT((u - Vector(Eigen::Vector3d(2, 0, -1))).norm(), 1e-12);
  EXPECT_THROW(load(R"({"dimension": 3, "control_selection": "10"})"), DeploymentError);
}

}  // namespace
}  // namespace sot::solver::test
