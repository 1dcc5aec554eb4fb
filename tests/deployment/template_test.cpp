
#include "deployment_fixture.hpp"

namespace sot::test {
namespace {

const char* const kTemplates = R"({
  "plugins": ["tutorial"],
  "templates": {
    "plant": {
      "args": {
        "name": {"type": "string"},
        "length": {"type": "number", "exclusiveMinimum": 0, "default": 1.0},
        "tilt": {"type": "number", "default": 0.0}
      },
      "entities": [{"name": "${name}", "type": "InvertedPendulum",
                    "params": {"length": "${length}", "state": [0, "${tilt}", 0, 0]}}],
      "evaluate": ["${name}.state"]
    }
  }
})";

TEST_F(DeploymentTest, TemplateArgsKeepTheirTypesAndDefaults) {
  write("lib/t.json", kTemplates);
  const std::string top = write("top.json", R"({"name": "t", "include": ["lib/t.json"],
    "instances": [{"template": "plant", "args": {"name": "a", "length": 2.0, "tilt": 0.2}},
                  {"template": "plant", "args": {"name": "b"}}]})");
  auto g = loader_.loadFile(top);
  EXPECT_EQ(g->pool.entity("a").call("getPendulumLength", {}).asDouble(), 2.0);
  EXPECT_EQ(g->pool.entity("b").call("getPendulumLength", {}).asDouble(), 1.0);
  EXPECT_EQ(g->pool.signal("a.state").peek().asVector()(1), 0.2);
  EXPECT_EQ(g->scheduler.extraSignals(), (std::vector<std::string>{"a.state", "b.state"}));
}

TEST_F(DeploymentTest, TemplateErrorsPointAtTheInstanceAndNameTheTemplatePlace) {
  const std::string lib = write("lib/t.json", kTemplates);
  const std::string top = write("top.json", R"({"name": "t", "include": ["lib/t.json"],
  "instances": [
    {"template": "plant", "args": {"name": "a", "length": -1}},
    {"template": "plant", "args": {"nmae": "b"}},
    {"template": "plnat"},
    {"template": "plant", "args": {"name": "bad name"}}
  ]})");
  const auto d = errorsOf(top);
  EXPECT_TRUE(hasDiagnostic(d, "/instances/0/args/length", "must be > 0, got -1"));
  EXPECT_TRUE(
      hasDiagnostic(d, "/instances/1/args/nmae", "has no arg \"nmae\" (did you mean \"name\"?)"));
  EXPECT_TRUE(hasDiagnostic(d, "/instances/1/args", "missing required arg \"name\""));
  EXPECT_TRUE(hasDiagnostic(d, "/instances/2/template",
                            "unknown template \"plnat\" (did you mean \"plant\"?)"));
  // Errors found after expansion are placed at the instance and name the template's line.
  EXPECT_TRUE(
      hasDiagnostic(d, "/instances/3",
                    "in template \"plant\" (" + lib + ":10:21 /templates/plant/entities/0/name)"));
  for (const auto& x : d) EXPECT_EQ(x.file, top) << x.text();
}

TEST_F(DeploymentTest, VariablesComeFromTheRobotFileAndUnknownOnesAreErrors) {
  write("robots/r/robot.json",
        R"({"name": "rr", "posture": [0, 0.3, 0, 0], "plugins": ["tutorial"]})");
  const std::string top = write("top.json", R"({"name": "t", "robot": "robots/r/robot.json",
    "entities": [{"name": "${robot.name}", "type": "InvertedPendulum",
                  "params": {"state": "${robot.posture}"}}]})");
  auto g = loader_.loadFile(top);
  EXPECT_EQ(g->pool.signal("rr.state").peek().asVector()(1), 0.3);
  const std::string bad = write("bad.json", R"({"name": "t", "robot": "robots/r/robot.json",
    "entities": [{"name": "x", "type": "InvertedPendulum", "params": {"length": "${robot.lenght}"}},
                 {"name": "y-${robot.posture}", "type": "InvertedPendulum"},
                 {"name": "z${robot.name", "type": "InvertedPendulum"}]})");
  const auto d = errorsOf(bad);
  EXPECT_TRUE(hasDiagnostic(d, "/entities/0/params/length", "unknown variable ${robot.lenght}"))
      << listed(d);
  EXPECT_TRUE(hasDiagnostic(d, "/entities/1/name", "cannot be part of a longer string"));
  EXPECT_TRUE(hasDiagnostic(d, "/entities/2/name", "unterminated ${"));
}

TEST_F(DeploymentTest, InstanceArgsTakeTheFilesVariables) {
  write("lib/t.json", kTemplates);
  write("robots/r/robot.json", R"({"name": "rr", "posture": [0, 0.25, 0, 0], "period": 0.002})");
  const std::string top = write("top.json", R"({"name": "t", "robot": "robots/r/robot.json",
    "include": ["lib/t.json"],
    "instances": [{"template": "plant", "args": {"name": "${robot.name}_a", "tilt": 0.1,
                                                 "length": "${robot.period}"}}]})");
  auto g = loader_.loadFile(top);
  EXPECT_EQ(g->pool.entity("rr_a").call("getPendulumLength", {}).asDouble(), 0.002);
  const std::string bad = write("bad.json", R"({"name": "t", "robot": "robots/r/robot.json",
    "include": ["lib/t.json"],
    "instances": [{"template": "plant", "args": {"name": "x", "tilt": "${robot.tilt}"}}]})");
  const auto d = errorsOf(bad);
  EXPECT_TRUE(hasDiagnostic(d, "/instances/0/args/tilt", "unknown variable ${robot.tilt}"))
      << listed(d);
}

TEST_F(DeploymentTest, DollarDollarBraceIsALiteral) {
  const std::string top = write("top.json", R"({"name": "t", "plugins": ["tutorial"],
    "entities": [{"name": "ok", "type": "InvertedPendulum"}],
    "templates": {"x": {"entities": [{"name": "$${not_a_var}", "type": "InvertedPendulum"}]}},
    "instances": [{"template": "x"}]})");
  const auto d = errorsOf(top);
  // The name is taken literally, and then refused as a name, not as a variable.
  EXPECT_TRUE(hasDiagnostic(d, "/instances/0", "${not_a_var}")) << listed(d);
  EXPECT_FALSE(hasDiagnostic(d, "/instances/0", "unknown variable"));
}

TEST_F(DeploymentTest, TemplateDefaultsMustFitTheirArgAndArgSchemasAreChecked) {
  const std::string top = write("top.json", R"({"name": "t", "plugins": ["tutorial"],
  "templates": {"x": {
    "args": {"r": {"type": "integer", "minimum": 0, "default": "zz"},
             "q": {"type": "string", "defualt": "q"}},
    "entities": [{"name": "p${r}", "type": "InvertedPendulum"}]}},
  "instances": [{"template": "x", "args": {"q": "a"}}]})");
  const auto d = errorsOf(top);
  EXPECT_TRUE(hasDiagnostic(d, "/templates/x/args/r/default", "expected an integer, got a string"))
      << listed(d);
  EXPECT_TRUE(hasDiagnostic(d, "/templates/x/args/q/defualt",
                            "unknown key \"defualt\" (did you mean \"default\"?)"));
}

TEST_F(DeploymentTest, PluginNamesTakeVariablesAndASignalIsSetOnce) {
  const std::string top = write("top.json", R"({"name": "t",
  "templates": {"x": {"args": {"lib": {"type": "string"}}, "plugins": ["${lib}"],
                      "entities": [{"name": "c", "type": "FeedbackController"}],
                      "set": {"c.gain": [1, 2, 3, 4]}}},
  "instances": [{"template": "x", "args": {"lib": "tutorial"}}],
  "set": {"c.gain": [4, 3, 2, 1], "c.state": [0, 0, 0, 0]}})");
  const auto d = errorsOf(top);
  ASSERT_EQ(d.size(), 1u) << listed(d);
  EXPECT_NE(d[0].message.find("\"c.gain\" is already set at"), std::string::npos) << d[0].text();
}

}  // namespace
}  // namespace sot::test
