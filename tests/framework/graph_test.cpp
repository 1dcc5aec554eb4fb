#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sot/graph.hpp>
#include <sot/json.hpp>

#include "test_signals.hpp"

namespace sot {
namespace {

/// clock.value -> left.x
void clockToLeft(Pool& pool) {
  auto& c = static_cast<test::Clock&>(pool.add(std::make_unique<test::Clock>("clock")));
  auto& l = static_cast<test::Offset&>(pool.add(std::make_unique<test::Offset>("left")));
  l.x.plug(c.value);
}

TEST(Graph, EdgesListEveryPlug) {
  Pool pool;
  clockToLeft(pool);
  std::vector<GraphEdge> edges = graphEdges(pool);
  ASSERT_EQ(edges.size(), 1u);
  EXPECT_EQ(edges[0].from, "clock.value");
  EXPECT_EQ(edges[0].to, "left.x");
}

TEST(Graph, DotHasNodesAndLabelledEdges) {
  Pool pool;
  clockToLeft(pool);
  std::string dot = graphToDot(pool);
  EXPECT_NE(dot.find("\"clock\" [label=\"clock\\nClock\"];"), std::string::npos) << dot;
  EXPECT_NE(dot.find("\"clock\" -> \"left\" [label=\"value -> x\"];"), std::string::npos) << dot;
}

TEST(Graph, GraphvizAcceptsTheDot) {
  Pool pool;
  clockToLeft(pool);
  pool.add(std::make_unique<test::Sum>("sum"));
  pool.plug("left.y", "sum.a");
  pool.plug("clock.value", "sum.b");
  const std::string file = ::testing::TempDir() + "sot_graph_test.dot";
  std::ofstream(file) << graphToDot(pool);
  const std::string command = std::string(SOT_DOT_EXECUTABLE) + " -Tcanon " + file + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buffer[256];
  while (std::fgets(buffer, sizeof(buffer), pipe) != nullptr) out += buffer;
  int status = ::pclose(pipe);
  EXPECT_EQ(status, 0) << out;
  EXPECT_NE(out.find("clock -> left"), std::string::npos) << out;
  EXPECT_NE(out.find("left -> sum"), std::string::npos) << out;
}

TEST(Graph, JsonExport) {
  Pool pool;
  clockToLeft(pool);
  nlohmann::json j = graphToJson(pool);
  EXPECT_EQ(j, nlohmann::json::parse(R"({
    "entities": [{"name": "clock", "type": "Clock", "roles": []},
                 {"name": "left", "type": "Offset", "roles": []}],
    "edges": [{"from": "clock.value", "to": "left.x"}]})"));
}

TEST(Graph, EntityDescriptionJson) {
  test::Offset e("e");
  e.x.setConstant(1.0);
  e.y(4);
  nlohmann::json j = toJson(e.describe());
  EXPECT_EQ(j["name"], "e");
  EXPECT_EQ(j["type"], "Offset");
  EXPECT_EQ(j["signals"][0],
            nlohmann::json::parse(
                R"({"name":"x","direction":"in","type":"double","status":"constant","time":null,
              "roles":[],"properties":{}})"));
  EXPECT_EQ(j["signals"][1]["time"], 4);
  EXPECT_TRUE(j["commands"].is_array());
  EXPECT_EQ(j["roles"], nlohmann::json::array());
  EXPECT_EQ(j["properties"], nlohmann::json::object());
}

/// An entity as a component declares its metadata.
class Solver : public Entity {
 public:
  explicit Solver(const std::string& name) : Entity(name) {
    setDescription("Solver", "");
    addCommand("list", "", [] { return std::string(); }).setReadOnly();
    addCommand("push", "", [](const std::string&) {});
    addRole("solver");
    setProperty("list_command", "list");
    status.addRole("bitfield").setProperty("bit0", "a task is not met");
  }
  Output<std::int64_t> status{this, "status"};
};

TEST(Graph, MetadataInJson) {
  Solver s("sot");
  const nlohmann::json j = toJson(s.describe());
  EXPECT_EQ(j["roles"], nlohmann::json::parse(R"(["solver"])"));
  EXPECT_EQ(j["properties"], nlohmann::json::parse(R"({"list_command": "list"})"));
  EXPECT_EQ(j["signals"][0]["roles"], nlohmann::json::parse(R"(["bitfield"])"));
  EXPECT_EQ(j["signals"][0]["properties"],
            nlohmann::json::parse(R"({"bit0": "a task is not met"})"));
  EXPECT_EQ(j["commands"][0]["name"], "list");
  EXPECT_EQ(j["commands"][0]["read_only"], true);
  EXPECT_EQ(j["commands"][1]["read_only"], false);
  Pool pool;
  pool.add(std::make_unique<Solver>("sot"));
  EXPECT_EQ(graphToJson(pool)["entities"][0]["roles"], nlohmann::json::parse(R"(["solver"])"));
}

}  // namespace
}  // namespace sot
