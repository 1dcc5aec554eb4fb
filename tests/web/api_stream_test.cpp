// signal.subscribe over WebSocket: rates, one tick per notification, many clients.
#include "api_server_fixture.hpp"

namespace sot::test {
namespace {

using std::chrono::milliseconds;

std::string subscribe(const std::vector<std::string>& signals, double rate, int id) {
  return Json{{"jsonrpc", "2.0"},
              {"method", "signal.subscribe"},
              {"params", {{"signals", signals}, {"rate_hz", rate}}},
              {"id", id}}
      .dump();
}

TEST_F(ApiServer, FiftyHertzSubscriptionsDeliverFiftyPerSecondFromOneTickEach) {
  std::vector<std::unique_ptr<WsClient>> clients;
  for (int i = 0; i < 4; ++i) {
    clients.push_back(std::make_unique<WsClient>(port_, "/api"));
    ASSERT_TRUE(clients.back()->connected());
    clients.back()->send(subscribe({"robot.state", "controller.force"}, 50.0, 1));
    const auto r = clients.back()->reply(1, milliseconds(2000));
    ASSERT_TRUE(r && r->find("subscription") != std::string::npos) << r.value_or("");
  }
  for (auto& c : clients) c->drain();
  std::this_thread::sleep_for(milliseconds(2000));
  for (auto& c : clients) {
    const std::vector<std::string> updates = c->drain();
    EXPECT_NEAR(static_cast<double>(updates.size()), 100.0, 10.0);
    std::int64_t last = -1;
    for (const std::string& u : updates) {
      const Json n = Json::parse(u);
      ASSERT_EQ(n["method"], "signal.update");
      const Json& p = n["params"];
      EXPECT_GT(p["tick"].get<std::int64_t>(), last);
      last = p["tick"];
      EXPECT_NEAR(p["time"].get<double>(), 0.001 * static_cast<double>(last), 1e-9);
      ASSERT_EQ(p["values"]["robot.state"].size(), 4u);
      EXPECT_TRUE(p["values"]["controller.force"].is_number());
    }
  }
  expectAlive();
}

TEST_F(ApiServer, UnsubscribeAndBadSubscriptions) {
  WsClient c(port_, "/api");
  ASSERT_TRUE(c.connected());
  c.send(subscribe({"robot.ghost"}, 10.0, 1));
  EXPECT_NE(c.reply(1, milliseconds(2000)).value_or("").find("-32002"), std::string::npos);
  c.send(subscribe({"robot.state"}, 0.0, 2));
  EXPECT_NE(c.reply(2, milliseconds(2000)).value_or("").find("-32602"), std::string::npos);
  c.send(subscribe({"robot.state"}, 100.0, 3));
  const Json r = Json::parse(c.reply(3, milliseconds(2000)).value_or("{}"));
  const std::int64_t id = r["result"]["subscription"];
  std::this_thread::sleep_for(milliseconds(200));
  c.send(Json{
      {"jsonrpc", "2.0"},
      {"method", "signal.unsubscribe"},
      {"params", {{"subscription", id}}},
      {"id",
       4}}.dump());
  EXPECT_NE(c.reply(4, milliseconds(2000)).value_or("").find("removed"), std::string::npos);
  c.drain();
  std::this_thread::sleep_for(milliseconds(200));
  EXPECT_TRUE(c.drain().empty()) << "no update after unsubscribe";
  expectAlive();
}

TEST_F(ApiServer, FiftyClientsAtOnceAndTheLimitBeyond) {
  std::vector<std::unique_ptr<WsClient>> clients;
  for (int i = 0; i < 50; ++i) {
    clients.push_back(std::make_unique<WsClient>(port_, "/api"));
    ASSERT_TRUE(clients.back()->connected()) << "client " << i;
  }
  for (int i = 0; i < 50; ++i) {
    clients[static_cast<std::size_t>(i)]->send(
        R"({"jsonrpc": "2.0", "method": "runtime.info", "id": 9})");
  }
  for (auto& c : clients) EXPECT_TRUE(c->reply(9, milliseconds(5000)).has_value());
  std::vector<std::unique_ptr<WsClient>> more;
  for (int i = 0; i < 20; ++i) more.push_back(std::make_unique<WsClient>(port_, "/api"));
  int refused = 0;
  for (auto& c : more) refused += c->connected() ? 0 : 1;
  EXPECT_EQ(refused, 6) << "64 clients at most";
  expectAlive();
}

}  // namespace
}  // namespace sot::test

namespace sot::test {
namespace {

class SlowClientServer : public ApiServer {
 protected:
  void SetUp() override {
    web::ServerOptions o;
    o.sendBufferBytes = 64u << 10;
    o.stuckSeconds = 1.0;
    startWith(o, {}, "/deploy/humanoid.json");  // its Jacobians make large updates
  }
};

TEST_F(SlowClientServer, AClientThatNeverReadsIsDroppedThenDisconnectedAndOthersKeepTheirRate) {
  StalledWsClient stalled(port_);
  ASSERT_TRUE(stalled.upgraded());
  const std::vector<std::string> big = {"dynamic.Jleft-ankle", "dynamic.Jright-ankle",
                                        "dynamic.Jright-wrist", "dynamic.Jgaze", "sot.control"};
  for (int i = 0; i < 16; ++i) stalled.send(subscribe(big, 1000.0, i));
  WsClient healthy(port_, "/api");
  ASSERT_TRUE(healthy.connected());
  healthy.send(subscribe({"device.state"}, 50.0, 1));
  ASSERT_TRUE(healthy.reply(1, milliseconds(2000)).has_value());
  healthy.drain();
  std::this_thread::sleep_for(milliseconds(2000));
  EXPECT_NEAR(static_cast<double>(healthy.drain().size()), 100.0, 10.0);
  for (int i = 0; i < 400 && server_->stats().disconnectedStuck == 0; ++i) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  const web::ServerStats st = server_->stats();
  EXPECT_GT(st.updatesDropped, 0u);
  EXPECT_EQ(st.disconnectedStuck, 1u);
  const Json health = Json::parse(http(port_, "GET", "/health").body);
  EXPECT_GT(health["updates_dropped"].get<std::uint64_t>(), 0u);
  EXPECT_EQ(health["disconnected_stuck"], 1);
  expectAlive();
}

}  // namespace
}  // namespace sot::test
