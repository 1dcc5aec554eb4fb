// Every method of docs/protocol.md over HTTP POST /rpc, against a real server.
#include <cmath>

#include "api_server_fixture.hpp"

namespace sot::test {
namespace {

TEST_F(ApiServer, RuntimeInfoStatsAndStateChanges) {
  const Json info = result("runtime.info");
  EXPECT_EQ(info["version"], api::kProtocolVersion);
  EXPECT_EQ(info["state"], "running");
  EXPECT_EQ(info["deployment"], "pendulum");
  EXPECT_DOUBLE_EQ(info["period"].get<double>(), 0.001);
  EXPECT_NEAR(info["time"].get<double>(), info["tick"].get<double>() * 0.001, 1e-12);
  const Json stats = result("runtime.stats");
  EXPECT_GT(stats["ticks"].get<int>(), 0);
  EXPECT_GT(stats["compute_us"]["p99"].get<double>(), 0.0);

  const std::int64_t paused = result("runtime.pause")["tick"];
  EXPECT_EQ(result("runtime.info")["state"], "paused");
  EXPECT_EQ(result("runtime.step", {{"ticks", 5}})["tick"], paused + 5);
  EXPECT_EQ(result("runtime.info")["tick"], paused + 5);
  result("runtime.start");
  EXPECT_EQ(result("runtime.info")["state"], "running");
  expectAlive();
}

TEST_F(ApiServer, FactoryEntitiesAndTheGraph) {
  bool found = false;
  for (const Json& t : result("factory.list")) {
    found |= t["type"] == "FeedbackController" && t["plugin"] == "tutorial";
  }
  EXPECT_TRUE(found);
  const Json list = result("entity.list");
  ASSERT_EQ(list.size(), 2u);
  EXPECT_EQ(list[1], (Json{{"name", "controller"}, {"type", "FeedbackController"}}));
  const Json d = result("entity.describe", {{"name", "controller"}});
  EXPECT_EQ(d["type"], "FeedbackController");
  EXPECT_EQ(d["signals"].size(), 3u);
  const Json g = result("graph.get");
  EXPECT_EQ(g["edges"].size(), 2u);
  EXPECT_NE(result("graph.dot")["dot"].get<std::string>().find("digraph"), std::string::npos);
}

TEST_F(ApiServer, SignalsGetSetPlugAndUnplug) {
  const Json gain = result("signal.get", {{"signal", "controller.gain"}});
  EXPECT_EQ(gain["type"], "vector");
  ASSERT_EQ(gain["value"].size(), 4u);
  EXPECT_TRUE(gain["time"].is_null()) << "a constant was never computed";
  EXPECT_TRUE(gain["tick"].is_null());
  const Json state = result("signal.get", {{"signal", "robot.state"}});
  EXPECT_NEAR(state["time"].get<double>(), 0.001 * state["tick"].get<double>(), 1e-12)
      << "time in seconds, tick the index";

  const Json zero = Json::array({0.0, 0.0, 0.0, 0.0});
  const std::int64_t at =
      result("signal.set", {{"signal", "controller.gain"}, {"value", zero}})["tick"];
  EXPECT_GE(at, 0);
  EXPECT_EQ(result("signal.get", {{"signal", "controller.gain"}})["value"], zero);
  // With no feedback the force read at the next tick is 0.
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(result("signal.get", {{"signal", "controller.force"}})["value"].get<double>(), 0.0);

  result("signal.unplug", {{"signal", "robot.force"}});
  // Unplugged, the input falls back to its constant.
  EXPECT_EQ(result("entity.describe", {{"name", "robot"}})["signals"][0]["status"], "constant");
  expectAlive();
  result("signal.plug", {{"from", "controller.force"}, {"to", "robot.force"}});
  EXPECT_EQ(result("entity.describe", {{"name", "robot"}})["signals"][0]["source"],
            "controller.force");
  expectAlive();
}

TEST_F(ApiServer, CommandsAndEntitiesAtRunTime) {
  EXPECT_DOUBLE_EQ(
      result("command.call", {{"entity", "robot"}, {"command", "getCartMass"}})["result"]
          .get<double>(),
      1.0);
  result("command.call", {{"entity", "robot"}, {"command", "setCartMass"}, {"args", {2.5}}});
  EXPECT_DOUBLE_EQ(
      result("command.call", {{"entity", "robot"}, {"command", "getCartMass"}})["result"]
          .get<double>(),
      2.5);

  result("entity.create", {{"name", "k2"}, {"type", "FeedbackController"}});
  EXPECT_EQ(result("entity.list").size(), 3u);
  EXPECT_EQ(result("command.call", {{"entity", "robot"}, {"command", "getCartMass"}})["result"]
                .get<double>(),
            2.5)
      << "the entities already there keep their state";
  result("entity.delete", {{"name", "k2"}});
  EXPECT_EQ(result("entity.list").size(), 2u);
  expectAlive();
}

TEST_F(ApiServer, DeploymentExportAndLoadRoundTrip) {
  const Json exported = result("deployment.export");
  EXPECT_EQ(exported["name"], "pendulum");
  result("signal.set", {{"signal", "controller.gain"}, {"value", {1.0, 2.0, 3.0, 4.0}}});
  result("deployment.load", {{"descriptor", exported}});
  EXPECT_EQ(result("signal.get", {{"signal", "controller.gain"}})["value"],
            exported["set"]["controller.gain"]);
  const Json patch = {{"entities", {{{"name", "k3"}, {"type", "FeedbackController"}}}}};
  result("deployment.load", {{"descriptor", patch}, {"partial", true}});
  EXPECT_EQ(result("entity.list").size(), 3u) << "a partial load adds to the running graph";
  result("entity.delete", {{"name", "k3"}});
  const Json again = result("deployment.export");
  EXPECT_EQ(again["entities"].size(), exported["entities"].size());
  EXPECT_EQ(again["plugs"], exported["plugs"]);
  expectAlive();
}

TEST_F(ApiServer, BatchesAndNotifications) {
  const std::string batch = R"([
    {"jsonrpc": "2.0", "method": "runtime.info", "id": 1},
    {"jsonrpc": "2.0", "method": "entity.list"},
    {"jsonrpc": "2.0", "method": "nope", "id": "b"},
    {"jsonrpc": "2.0", "method": "signal.get", "params": {"signal": "robot.state"}, "id": 3}])";
  const HttpResponse r = rpc(port_, batch);
  ASSERT_EQ(r.status, 200);
  const Json replies = Json::parse(r.body);
  ASSERT_EQ(replies.size(), 3u) << "no reply to the notification";
  EXPECT_EQ(replies[0]["id"], 1);
  EXPECT_EQ(replies[1]["id"], "b");
  EXPECT_EQ(replies[1]["error"]["code"], -32601);
  EXPECT_EQ(replies[2]["id"], 3);
  const HttpResponse n = rpc(port_, R"({"jsonrpc": "2.0", "method": "runtime.info"})");
  EXPECT_EQ(n.status, 204);
  EXPECT_TRUE(n.body.empty());
}

}  // namespace
}  // namespace sot::test

namespace sot::test {
namespace {

TEST_F(ApiServer, ALongCallHoldsNeitherStreamsNorHealth) {
  WsClient streamer(port_, "/api");
  ASSERT_TRUE(streamer.connected());
  streamer.send(
      R"({"jsonrpc": "2.0", "method": "signal.subscribe", "params": {"signals": ["robot.state"], "rate_hz": 50}, "id": 1})");
  ASSERT_TRUE(streamer.reply(1, std::chrono::milliseconds(2000)).has_value());
  result("runtime.pause");
  // 1500 ticks at 1 kHz: the step call waits 1.5 s for the loop.
  HttpResponse stepped;
  std::thread slow([&] {
    stepped =
        rpc(port_,
            R"({"jsonrpc": "2.0", "method": "runtime.step", "params": {"ticks": 1500}, "id": 2})",
            kToken);
  });
  streamer.drain();
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  const HttpResponse health = http(port_, "GET", "/health");
  const double healthSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() - 0.2;
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  const std::size_t updates = streamer.drain().size();
  slow.join();
  EXPECT_NE(stepped.body.find("\"tick\""), std::string::npos) << stepped.body;
  EXPECT_EQ(health.status, 200);
  EXPECT_LT(healthSeconds, 0.1) << "/health waited for the call";
  EXPECT_NEAR(static_cast<double>(updates), 50.0, 8.0) << "the stream went on during the step";
  result("runtime.start");
  expectAlive();
}

}  // namespace
}  // namespace sot::test

namespace sot::test {
namespace {

TEST_F(ApiServer, EveryWriteBeforeATickIsCheckedAndSeenByIt) {
  result("runtime.pause");
  const Json state = result("signal.get", {{"signal", "robot.state"}, {"recompute", true}});
  const std::int64_t next = result(
      "signal.set", {{"signal", "controller.gain"}, {"value", {1.0, 0.0, 0.0, 0.0}}})["tick"];
  // The same boundary, a second write: still rehearsed, and the one the tick uses.
  const Json wrong = call("signal.set", {{"signal", "controller.gain"}, {"value", {1.0, 2.0}}});
  EXPECT_EQ(errorCode(wrong), -32602) << wrong.dump();
  EXPECT_EQ(result("signal.set",
                   {{"signal", "controller.gain"}, {"value", {0.0, 2.0, 0.0, 0.0}}})["tick"],
            next);
  result("runtime.step", {{"ticks", 1}});
  const double force = result("signal.get", {{"signal", "controller.force"}})["value"];
  EXPECT_DOUBLE_EQ(force, -2.0 * state["value"][1].get<double>())
      << "force = -gain . state at tick " << next;
  result("runtime.start");
  expectAlive();
}

}  // namespace
}  // namespace sot::test

namespace sot::test {
namespace {

/// The next runtime.fault notification `c` receives within 2 s, or null.
Json nextFaultNotification(WsClient& c) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(2);
  while (std::chrono::steady_clock::now() < deadline) {
    const auto m = c.receive(std::chrono::milliseconds(100));
    if (!m) continue;
    const Json n = Json::parse(*m, nullptr, false);
    if (n.value("method", "") == "runtime.fault") return n["params"];
  }
  return Json();
}

TEST_F(ApiServer, AFaultIsReportedEverywhereTheClockGoesOnAndStartClearsIt) {
  WsClient watcher(port_, "/api");  // no subscription: it is told all the same
  ASSERT_TRUE(watcher.connected());
  EXPECT_TRUE(result("runtime.stats")["fault"].is_null());
  EXPECT_TRUE(result("entity.describe", {{"name", "controller"}})["fault"].is_null());
  // A command is not rehearsed: a gain of the wrong size faults the next tick.
  result("command.call",
         {{"entity", "controller"}, {"command", "setGain"}, {"args", {{1.0, 2.0}}}});
  for (int i = 0; i < 100 && !runtime_->status().faulted; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  const Json info = result("runtime.info");
  ASSERT_TRUE(info["faulted"].get<bool>());
  EXPECT_EQ(info["fault"], "signal controller.gain: size 2, expected 4 (the size of state)");
  EXPECT_EQ(Json::parse(http(port_, "GET", "/health").body)["status"], "faulted");
  const Json fault = result("runtime.stats")["fault"];
  EXPECT_EQ(fault["code"], "invalid argument");
  EXPECT_EQ(fault["entity"], "controller");
  EXPECT_EQ(fault["signal"], "gain");
  EXPECT_EQ(fault["message"], "size 2, expected 4 (the size of state)");
  ASSERT_TRUE(fault["tick"].is_number_integer());
  EXPECT_EQ(result("entity.describe", {{"name", "controller"}})["fault"], fault);
  EXPECT_TRUE(result("entity.describe", {{"name", "robot"}})["fault"].is_null());
  const Json told = nextFaultNotification(watcher);
  EXPECT_EQ(told["fault"], fault);
  // The clock goes on while the fault is latched.
  const std::int64_t tick = result("runtime.info")["tick"];
  std::this_thread::sleep_for(std::chrono::milliseconds(30));
  EXPECT_GT(result("runtime.info")["tick"].get<std::int64_t>(), tick);
  result("command.call",
         {{"entity", "controller"}, {"command", "setGain"}, {"args", {{0.0, 0.0, 0.0, 0.0}}}});
  result("runtime.start");
  EXPECT_TRUE(nextFaultNotification(watcher)["fault"].is_null()) << "told of the clear too";
  EXPECT_TRUE(result("runtime.stats")["fault"].is_null());
  EXPECT_TRUE(result("entity.describe", {{"name", "controller"}})["fault"].is_null());
  expectAlive();
}

TEST_F(ApiServer, ResetIsRefusedWhileRunningAndResetsTheEntitiesWhenPaused) {
  const Json refused = call("runtime.reset");
  EXPECT_EQ(errorCode(refused), -32009) << refused.dump();
  EXPECT_NE(refused["error"].value("message", "").find("runtime.pause first"), std::string::npos);
  // The cart-pole's posture in robots/cartpole/robot.json: its configured state.
  const Json initial = Json::array({0.0, 0.1, 0.0, 0.0});
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  result("runtime.pause");
  EXPECT_NE(result("signal.get", {{"signal", "robot.state"}})["value"], initial) << "it moved";
  const std::int64_t tick = result("runtime.info")["tick"];
  EXPECT_EQ(result("runtime.reset")["tick"], tick) << "the tick counter goes on";
  const Json after = result("signal.get", {{"signal", "robot.state"}});
  EXPECT_EQ(after["value"], initial);
  EXPECT_TRUE(after["tick"].is_null()) << "as after configuration";
  result("runtime.step", {{"ticks", 1}});
  EXPECT_EQ(result("signal.get", {{"signal", "robot.state"}})["tick"], tick);
  result("runtime.start");
  expectAlive();
}

}  // namespace
}  // namespace sot::test
