// What clients read of the graph beyond values: metadata, read-only commands without the
// token, and graph.changed after each change of the graph.
#include "api_server_fixture.hpp"

namespace sot::test {
namespace {

using std::chrono::milliseconds;

TEST_F(ApiServer, DescriptionsCarryMetadataAndReadOnlyFlags) {
  const Json d = result("entity.describe", {{"name", "robot"}});
  ASSERT_TRUE(d["roles"].is_array());
  ASSERT_TRUE(d["properties"].is_object());
  std::map<std::string, bool> readOnly;
  for (const Json& c : d["commands"]) readOnly[c["name"]] = c["read_only"];
  EXPECT_TRUE(readOnly.at("getCartMass"));
  EXPECT_TRUE(readOnly.at("getPendulumLength"));
  EXPECT_FALSE(readOnly.at("setCartMass"));
  EXPECT_FALSE(readOnly.at("incr"));
  for (const Json& s : d["signals"]) {
    EXPECT_TRUE(s["roles"].is_array()) << s.dump();
    EXPECT_TRUE(s["properties"].is_object()) << s.dump();
  }
  for (const Json& e : result("graph.get")["entities"]) EXPECT_TRUE(e["roles"].is_array());
}

TEST_F(ApiServer, AReadOnlyCommandNeedsNoTokenOnLoopbackAndOthersDo) {
  const Json get = {{"entity", "robot"}, {"command", "getCartMass"}};
  const Json got = call("command.call", get, "");
  ASSERT_TRUE(got.contains("result")) << got.dump();
  EXPECT_DOUBLE_EQ(got["result"]["result"].get<double>(), 1.0);
  const Json set =
      call("command.call", {{"entity", "robot"}, {"command", "setCartMass"}, {"args", {3.0}}}, "");
  EXPECT_EQ(errorCode(set), -32001) << set.dump();
  EXPECT_NE(set["error"]["message"].get<std::string>().find("robot.setCartMass"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(result("command.call", get)["result"].get<double>(), 1.0) << "unchanged";
  // With the token both go through.
  result("command.call", {{"entity", "robot"}, {"command", "setCartMass"}, {"args", {3.0}}});
  EXPECT_DOUBLE_EQ(result("command.call", get)["result"].get<double>(), 3.0);
  // Over WebSocket without the token, the same.
  WsClient reader(port_, "/api");
  ASSERT_TRUE(reader.connected());
  reader.send(R"({"jsonrpc": "2.0", "method": "command.call", "params": {"entity": "robot", )"
              R"("command": "getCartMass"}, "id": 1})");
  EXPECT_NE(reader.reply(1, milliseconds(2000)).value_or("").find("\"result\":3.0"),
            std::string::npos);
  reader.send(R"({"jsonrpc": "2.0", "method": "command.call", "params": {"entity": "robot", )"
              R"("command": "incr", "args": [0.001]}, "id": 2})");
  EXPECT_NE(reader.reply(2, milliseconds(2000)).value_or("").find("-32001"), std::string::npos);
  expectAlive();
}

/// Bound to loopback, but told otherwise: every call needs the token, read-only commands too.
class NotLoopbackServer : public ApiServer {
 protected:
  void SetUp() override {
    api::ApiOptions o;
    o.loopback = false;
    startWith(web::ServerOptions{}, o);
  }
};

TEST_F(NotLoopbackServer, EveryCommandNeedsTheToken) {
  const Json got = call("command.call", {{"entity", "robot"}, {"command", "getCartMass"}}, "");
  EXPECT_EQ(errorCode(got), -32001) << got.dump();
  EXPECT_DOUBLE_EQ(
      result("command.call", {{"entity", "robot"}, {"command", "getCartMass"}})["result"]
          .get<double>(),
      1.0);
}

/// The graph.changed notifications a WebSocket client received (after `wait`), by version.
std::vector<std::int64_t> graphChanges(WsClient& client, milliseconds wait) {
  std::this_thread::sleep_for(wait);
  std::vector<std::int64_t> versions;
  for (const std::string& m : client.drain()) {
    const Json n = Json::parse(m);
    if (n.value("method", "") != "graph.changed") continue;
    EXPECT_FALSE(n.contains("id")) << "a notification: " << m;
    versions.push_back(n["params"]["version"]);
  }
  return versions;
}

TEST_F(ApiServer, EveryClientIsToldOfEachChangeOfTheGraph) {
  // Neither subscribed nor authenticated: graph.changed reaches it all the same.
  WsClient watcher(port_, "/api");
  ASSERT_TRUE(watcher.connected());
  const milliseconds settle(150);
  EXPECT_TRUE(graphChanges(watcher, settle).empty()) << "nothing at connection";
  const std::int64_t start = result("graph.get")["version"];

  // Values and reads change no graph.
  result("signal.set", {{"signal", "controller.gain"}, {"value", {0, 0, 0, 0}}});
  result("command.call", {{"entity", "robot"}, {"command", "setCartMass"}, {"args", {2.0}}});
  result("command.call", {{"entity", "robot"}, {"command", "getCartMass"}});
  EXPECT_TRUE(graphChanges(watcher, settle).empty());

  const auto expectOne = [&](const std::string& what, std::int64_t version) {
    const std::vector<std::int64_t> seen = graphChanges(watcher, settle);
    ASSERT_EQ(seen.size(), 1u) << what;
    EXPECT_EQ(seen[0], version) << what;
    EXPECT_EQ(result("graph.get")["version"], version) << what;
  };
  result("signal.unplug", {{"signal", "robot.force"}});
  expectOne("unplug", start + 1);
  result("signal.plug", {{"from", "controller.force"}, {"to", "robot.force"}});
  expectOne("plug", start + 2);
  // A plugged input set to a value becomes a constant: an edge less.
  result("signal.set", {{"signal", "robot.force"}, {"value", 0.0}});
  expectOne("an input turned constant", start + 3);
  result("signal.plug", {{"from", "controller.force"}, {"to", "robot.force"}});
  result("entity.create", {{"name", "k2"}, {"type", "FeedbackController"}});
  const std::vector<std::int64_t> burst = graphChanges(watcher, settle);
  ASSERT_FALSE(burst.empty());
  EXPECT_EQ(burst.back(), start + 5) << "the newest version last";
  result("entity.delete", {{"name", "k2"}});
  expectOne("delete", start + 6);
  result("deployment.load", {{"descriptor", result("deployment.export")}});
  expectOne("deployment.load", start + 7);
  // A refused change is no change.
  EXPECT_EQ(errorCode(call("signal.plug", {{"from", "robot.state"}, {"to", "robot.force"}})),
            -32004);
  EXPECT_TRUE(graphChanges(watcher, settle).empty());
  expectAlive();
}

TEST_F(ApiServer, ACommandThatAddsSignalsChangesTheGraph) {
  const Json patch = {{"plugins", {"operators"}},
                      {"entities", {{{"name", "sum"}, {"type", "Add_of_double"}}}},
                      {"set", {{"sum.sin0", 1.0}, {"sum.sin1", 2.0}}}};
  result("deployment.load", {{"descriptor", patch}, {"partial", true}});
  WsClient watcher(port_, "/api");
  ASSERT_TRUE(watcher.connected());
  const milliseconds settle(150);
  const std::int64_t start = result("graph.get")["version"];
  const Json count = {{"entity", "sum"}, {"command", "getSignalNumber"}};
  EXPECT_EQ(call("command.call", count, "")["result"]["result"], 2) << "read-only: no token";
  EXPECT_TRUE(graphChanges(watcher, settle).empty());
  result("command.call", {{"entity", "sum"}, {"command", "setSignalNumber"}, {"args", {1}}});
  const std::vector<std::int64_t> seen = graphChanges(watcher, settle);
  ASSERT_EQ(seen.size(), 1u);
  EXPECT_EQ(seen[0], start + 1);
  EXPECT_EQ(result("entity.describe", {{"name", "sum"}})["signals"].size(), 2u) << "sin0, sout";
  expectAlive();
}

}  // namespace
}  // namespace sot::test
