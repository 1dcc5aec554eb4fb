// Every error code, and hostile input over HTTP and WebSocket: after each case the loop still
// ticks and the server still answers.
#include <unistd.h>

#include <cmath>

#include "api_server_fixture.hpp"

namespace sot::test {
namespace {

using std::chrono::milliseconds;

TEST_F(ApiServer, EveryErrorCodeNamesWhatIsAtFault) {
  const auto code = [&](const std::string& method, const Json& params, const std::string& token,
                        int expected, const std::string& mention) {
    const Json r = call(method, params, token);
    ASSERT_TRUE(r.contains("error")) << method << " " << params.dump() << ": " << r.dump();
    EXPECT_EQ(errorCode(r), expected) << method << " " << params.dump() << ": " << r.dump();
    const std::string message = r["error"].value("message", "");
    EXPECT_NE(message.find(mention), std::string::npos) << message;
    expectStillTicking(method + " " + params.dump());
  };
  code("nope.method", Json::object(), kToken, -32601, "nope.method");
  code("signal.set", {{"signal", "controller.gain"}, {"value", {0, 0, 0, 0}}}, "", -32001,
       "signal.set");
  code("entity.describe", {{"name", "ghost"}}, kToken, -32002, "ghost");
  code("signal.get", {{"signal", "controller.ghost"}}, kToken, -32002, "ghost");
  code("entity.create", {{"name", "controller"}, {"type", "FeedbackController"}}, kToken, -32003,
       "controller");
  code("signal.plug", {{"from", "robot.state"}, {"to", "robot.force"}}, kToken, -32004,
       "robot.force");
  // A value the next tick would fail on is refused, and the graph keeps the old one.
  const Json gain = result("signal.get", {{"signal", "controller.gain"}})["value"];
  code("signal.set", {{"signal", "controller.gain"}, {"value", {1, 2}}}, kToken, -32602,
       "signal controller.gain: size 2, expected 4 (the size of state)");
  EXPECT_EQ(result("signal.get", {{"signal", "controller.gain"}})["value"], gain);
  code("signal.set", {{"signal", "controller.gain"}, {"value", "fast"}}, kToken, -32602,
       "controller.gain");
  code("signal.get", {{"signal", 5}}, kToken, -32602, "params.signal");
  code("signal.get", Json::object(), kToken, -32602, "params.signal");
  code("runtime.step", {{"ticks", 3}}, kToken, -32009, "paused");
  code("runtime.step", {{"ticks", -1}}, kToken, -32602, "params.ticks");
  code("signal.subscribe", {{"signals", {"robot.state"}}, {"rate_hz", 10}}, kToken, -32011,
       "WebSocket");
  code("signal.unplug", {{"signal", "controller.gain"}}, kToken, -32602, "not plugged");
  code("command.call", {{"entity", "robot"}, {"command", "setCartMass"}, {"args", {"heavy"}}},
       kToken, -32602, "args[0]");
  code("command.call", {{"entity", "robot"}, {"command", "fly"}}, kToken, -32002, "fly");
  code("auth", {{"token", "guess"}}, "", -32001, "wrong token");
  const Json bad = call("deployment.load", {{"descriptor", {{"name", "x"}, {"entities", 3}}}});
  EXPECT_EQ(errorCode(bad), -32008) << bad.dump();
  ASSERT_TRUE(bad["error"]["data"]["diagnostics"].is_array());
  EXPECT_EQ(bad["error"]["data"]["diagnostics"][0]["pointer"], "/entities");
  // Unplugging an input the schedule needs is refused and leaves the graph as it was.
  code("signal.unplug", {{"signal", "controller.state"}}, kToken, -32006, "controller.state");
  expectAlive();
}

TEST_F(ApiServer, APlugThatClosesACycleIsRefused) {
  const Json patch = {{"plugins", {"operators"}},
                      {"entities", {{{"name", "sum"}, {"type", "Add_of_double"}}}},
                      {"set", {{"sum.sin0", 1.0}, {"sum.sin1", 2.0}}}};
  result("deployment.load", {{"descriptor", patch}, {"partial", true}});
  const Json r = call("signal.plug", {{"from", "sum.sout"}, {"to", "sum.sin1"}});
  EXPECT_EQ(errorCode(r), -32005) << r.dump();
  EXPECT_NE(r["error"]["message"].get<std::string>().find("sum.sin1"), std::string::npos);
  EXPECT_EQ(result("signal.get", {{"signal", "sum.sin1"}})["value"], 2.0) << "left as it was";
  expectAlive();
}

TEST_F(ApiServer, ARefusedWriteOnAnOutputPutsItBack) {
  const Json state = result("signal.get", {{"signal", "robot.state"}});
  const Json stored = call("signal.set", {{"signal", "robot.state"}, {"value", {0.0, 0.0}}});
  EXPECT_EQ(errorCode(stored), -32602) << stored.dump();
  const Json now = result("signal.get", {{"signal", "robot.state"}});
  EXPECT_EQ(now["value"].size(), 4u) << "the stored state is back";
  const Json computed = call("signal.set", {{"signal", "controller.force"}, {"value", 1.0}});
  ASSERT_TRUE(computed.contains("result")) << "a computed output may become a constant";
  result("signal.set", {{"signal", "controller.gain"}, {"value", {1.0, 2.0, 3.0, 4.0}}});
  const Json described = result("entity.describe", {{"name", "controller"}});
  EXPECT_EQ(described["signals"][2]["status"], "constant");
  (void)state;
  expectAlive();
}

TEST_F(ApiServer, BatchesAndHandshakesAreBounded) {
  Json batch = Json::array();
  for (int i = 0; i < 300; ++i)
    batch.push_back({{"jsonrpc", "2.0"}, {"method", "runtime.info"}, {"id", i}});
  const Json refused = Json::parse(rpc(port_, batch.dump()).body);
  EXPECT_EQ(refused["error"]["code"], -32600) << refused.dump().substr(0, 200);
  EXPECT_NE(refused["error"]["message"].get<std::string>().find("at most 256"), std::string::npos);
  WsClient malformed(port_, "/api?token=%zz");
  EXPECT_EQ(malformed.handshakeStatus(), 401) << "a token that does not decode is a wrong token";
  // Handshakes dropped at once never keep a place: 70 of them, then a client still gets in.
  for (int i = 0; i < 70; ++i) StalledWsClient gone(port_);
  WsClient after(port_, "/api");
  EXPECT_TRUE(after.connected());
  expectAlive();
}

TEST_F(ApiServer, MalformedMessagesGetJsonRpcErrors) {
  const std::vector<std::pair<std::string, int>> cases = {
      {"{", -32700},
      {"", -32700},
      {"\xff\xfe", -32700},
      {"[]", -32600},
      {"42", -32600},
      {"\"runtime.info\"", -32600},
      {R"({"method": "runtime.info", "id": 1})", -32600},
      {R"({"jsonrpc": "1.0", "method": "runtime.info", "id": 1})", -32600},
      {R"({"jsonrpc": "2.0", "method": 5, "id": 1})", -32600},
      {R"({"jsonrpc": "2.0", "method": "runtime.info", "id": {"a": 1}})", -32600},
      {R"({"jsonrpc": "2.0", "method": "runtime.info", "params": 3, "id": 1})", -32600},
      {R"({"jsonrpc": "2.0", "method": "entity.describe", "params": ["robot"], "id": 1})", -32602},
      {R"({"jsonrpc": "2.0", "method": "signal.set", "params": {"signal": "controller.gain", "value": [1, 2, 3, NaN]}, "id": 1})",
       -32700},
      {R"({"jsonrpc": "2.0", "method": "signal.set", "params": {"signal": "controller.gain", "value": [1, 2, 3, 1e999]}, "id": 1})",
       -32700},
      {std::string(100, '[') + std::string(100, ']'), -32600},
  };
  for (const auto& [body, expected] : cases) {
    const HttpResponse r = rpc(port_, body, kToken);
    ASSERT_EQ(r.status, 200) << body;
    const Json reply = Json::parse(r.body, nullptr, false);
    const Json& one = reply.is_array() ? reply[0] : reply;
    EXPECT_EQ(one["error"]["code"], expected) << body << " -> " << r.body;
    expectStillTicking(body.substr(0, 80));
  }
  expectAlive();
}

TEST_F(ApiServer, HttpRefusalsAreStatusesWithAMessage) {
  const std::map<std::string, std::string> json{{"Content-Type", "application/json"}};
  const std::string info = R"({"jsonrpc": "2.0", "method": "runtime.info", "id": 1})";
  auto withHeader = [&](const std::string& k, const std::string& v) {
    auto h = json;
    h[k] = v;
    return h;
  };
  EXPECT_EQ(http(port_, "POST", "/rpc", withHeader("Host", "evil.example:80"), info).status, 403);
  EXPECT_EQ(http(port_, "POST", "/rpc", withHeader("Origin", "http://evil.example"), info).status,
            403);
  EXPECT_EQ(http(port_, "POST", "/rpc",
                 withHeader("Origin", "http://127.0.0.1:" + std::to_string(port_)), info)
                .status,
            200);
  EXPECT_EQ(http(port_, "POST", "/rpc", {{"Content-Type", "text/plain"}}, info).status, 415);
  EXPECT_EQ(http(port_, "GET", "/rpc").status, 405);
  EXPECT_EQ(http(port_, "DELETE", "/index.html").status, 405);
  EXPECT_EQ(http(port_, "POST", "/rpc", withHeader("Authorization", "Bearer wrong"), info).status,
            401);
  const HttpResponse huge = http(port_, "POST", "/rpc", json, std::string(2u << 20, ' '));
  EXPECT_TRUE(huge.status == 413 || huge.status == 400) << huge.status;
  for (const char* path : {"/../CMakeLists.txt", "/%2e%2e/CMakeLists.txt", "/.git/config",
                           "/a/../../x", "/%00", "/..%2fCMakeLists.txt", "/nope.js"}) {
    EXPECT_EQ(http(port_, "GET", path).status, 404) << path;
  }
  // A link inside the folder that points outside it is not followed.
  const std::string link = std::string(SOT_TEST_SOURCE_DIR) + "/web/dashboard/outside-link.txt";
  ::unlink(link.c_str());
  ASSERT_EQ(::symlink((std::string(SOT_TEST_SOURCE_DIR) + "/CMakeLists.txt").c_str(), link.c_str()),
            0);
  const int linked = http(port_, "GET", "/outside-link.txt").status;
  ::unlink(link.c_str());
  EXPECT_EQ(linked, 404);
  const HttpResponse index = http(port_, "GET", "/");
  EXPECT_EQ(index.status, 200);
  EXPECT_EQ(index.headers.at("content-type"), "text/html; charset=utf-8");
  EXPECT_EQ(index.headers.at("cache-control"), "no-cache");
  const HttpResponse again =
      http(port_, "GET", "/index.html", {{"If-None-Match", index.headers.at("etag")}});
  EXPECT_EQ(again.status, 304);
  const HttpResponse head = http(port_, "HEAD", "/index.html");
  EXPECT_EQ(head.status, 200);
  EXPECT_TRUE(head.body.empty());
  EXPECT_EQ(head.headers.at("content-length"), std::to_string(index.body.size()));
  const HttpResponse headHealth = http(port_, "HEAD", "/health");
  EXPECT_EQ(headHealth.status, 200);
  EXPECT_TRUE(headHealth.body.empty());
  EXPECT_EQ(http(port_, "HEAD", "/nope.js").body, "");
  const HttpResponse health = http(port_, "GET", "/health");
  EXPECT_EQ(health.status, 200);
  EXPECT_EQ(Json::parse(health.body)["status"], "ok");
  EXPECT_EQ(rawHttp(port_, "garbage\r\n\r\n").status, 400);
  expectAlive();
}

TEST_F(ApiServer, WebSocketSecurity) {
  const std::string origin = "http://127.0.0.1:" + std::to_string(port_);
  {
    WsClient foreign(port_, "/api", {{"Origin", "http://evil.example"}});
    EXPECT_FALSE(foreign.connected());
    EXPECT_EQ(foreign.handshakeStatus(), 403);
  }
  {
    WsClient wrongToken(port_, "/api?token=nope");
    EXPECT_FALSE(wrongToken.connected());
    EXPECT_EQ(wrongToken.handshakeStatus(), 401);
  }
  {
    WsClient elsewhere(port_, "/other");
    EXPECT_EQ(elsewhere.handshakeStatus(), 404);
  }
  // A page elsewhere resolving to this machine (DNS rebinding) still sends its own Host.
  const HttpResponse rebound =
      rawHttp(port_,
              "GET /api HTTP/1.1\r\nHost: evil.example:80\r\nUpgrade: websocket\r\nConnection: "
              "Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: "
              "13\r\n\r\n");
  EXPECT_EQ(rebound.status, 403);
  WsClient reader(port_, "/api", {{"Origin", origin}});
  ASSERT_TRUE(reader.connected());
  reader.send(
      R"({"jsonrpc": "2.0", "method": "signal.set", "params": {"signal": "controller.gain", "value": [0, 0, 0, 0]}, "id": 1})");
  EXPECT_NE(reader.reply(1, milliseconds(2000)).value_or("").find("-32001"), std::string::npos);
  reader.send(std::string(R"({"jsonrpc": "2.0", "method": "auth", "params": {"token": ")") +
              kToken + R"("}, "id": 2})");
  EXPECT_NE(reader.reply(2, milliseconds(2000)).value_or("").find("authenticated"),
            std::string::npos);
  reader.send(
      R"({"jsonrpc": "2.0", "method": "signal.get", "params": {"signal": "controller.gain"}, "id": 3})");
  EXPECT_NE(reader.reply(3, milliseconds(2000)).value_or("").find("result"), std::string::npos);
  WsClient writer(port_, std::string("/api?token=") + kToken);
  ASSERT_TRUE(writer.connected());
  writer.send(
      R"({"jsonrpc": "2.0", "method": "signal.set", "params": {"signal": "controller.gain", "value": [0, 0, 0, 0]}, "id": 4})");
  EXPECT_NE(writer.reply(4, milliseconds(2000)).value_or("").find("tick"), std::string::npos);
  // A message above the size limit closes the connection; others are untouched.
  writer.send(std::string(2u << 20, ' '));
  for (int i = 0; i < 100 && !writer.closedByServer(); ++i) {
    std::this_thread::sleep_for(milliseconds(10));
  }
  EXPECT_TRUE(writer.closedByServer());
  reader.send(R"({"jsonrpc": "2.0", "method": "runtime.info", "id": 5})");
  EXPECT_TRUE(reader.reply(5, milliseconds(2000)).has_value());
  expectAlive();
}

/// A write budget small enough that calls waiting for the loop (1 ms each) exceed it.
class RateLimitedServer : public ApiServer {
 protected:
  void SetUp() override {
    api::ApiOptions o;
    o.writesPerSecond = 20.0;
    o.writeBurst = 40.0;
    startWith(web::ServerOptions{}, o);
  }
};

TEST_F(RateLimitedServer, WritesAreRateLimitedPerClient) {
  WsClient writer(port_, std::string("/api?token=") + kToken);
  ASSERT_TRUE(writer.connected());
  const int n = 600;  // above the default burst of 400
  int limited = 0, answered = 0;
  for (int first = 0; first < n; first += 16) {  // 16 calls in flight, the per-client bound
    for (int i = first; i < first + 16; ++i) {
      writer.send(
          R"({"jsonrpc": "2.0", "method": "signal.set", "params": {"signal": "controller.gain", "value": [0, 0, 0, 0]}, "id": )" +
          std::to_string(100 + i) + "}");
    }
    for (int i = first; i < first + 16; ++i) {
      const auto r = writer.reply(100 + i, milliseconds(5000));
      if (!r) break;
      ++answered;
      limited += r->find("-32012") != std::string::npos ? 1 : 0;
    }
  }
  EXPECT_EQ(answered, 608);
  // 40 at once, then 20 per second: most of 608 writes made in a few seconds are refused.
  EXPECT_GT(limited, 400);
  EXPECT_LT(limited, 608 - 40);
  // A 17th call in flight is refused at once (busy), whatever it is.
  for (int i = 0; i < 40; ++i) {
    writer.send(R"({"jsonrpc": "2.0", "method": "runtime.info", "id": 5000})");
  }
  std::this_thread::sleep_for(milliseconds(300));
  int busy = 0;
  for (const std::string& m : writer.drain()) busy += m.find("-32009") != std::string::npos ? 1 : 0;
  EXPECT_GT(busy, 0);
  // Over HTTP, one budget per remote address.
  Json batch = Json::array();
  for (int i = 0; i < 256; ++i) {
    batch.push_back({{"jsonrpc", "2.0"},
                     {"method", "signal.set"},
                     {"params", {{"signal", "controller.gain"}, {"value", {0, 0, 0, 0}}}},
                     {"id", i}});
  }
  int httpLimited = 0;
  for (int round = 0; round < 2; ++round) {
    const Json replies = Json::parse(rpc(port_, batch.dump(), kToken).body);
    ASSERT_TRUE(replies.is_array());
    for (const Json& r : replies) httpLimited += r.contains("error") ? 1 : 0;
  }
  EXPECT_GT(httpLimited, 0);
  expectAlive();
}

}  // namespace
}  // namespace sot::test
