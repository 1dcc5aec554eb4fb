// The bodies the server writes itself, read back by a JSON parser.
#include <gtest/gtest.h>

#include <json_bodies.hpp>
#include <nlohmann/json.hpp>

namespace sot::web {
namespace {

using Json = nlohmann::json;

TEST(JsonBodies, HealthHasEveryMemberInTheDocumentedOrder) {
  Health h;
  h.faulted = true;
  h.state = "paused";
  h.tick = 1234567890123;
  h.clients = 3;
  h.updatesDropped = 17;
  h.disconnectedStuck = 2;
  const std::string text = healthBody(h);
  const Json body = Json::parse(text);
  EXPECT_EQ(body.size(), 6u);
  EXPECT_EQ(body["status"], "faulted");
  EXPECT_EQ(body["state"], "paused");
  EXPECT_EQ(body["tick"], 1234567890123);
  EXPECT_EQ(body["clients"], 3);
  EXPECT_EQ(body["updates_dropped"], 17);
  EXPECT_EQ(body["disconnected_stuck"], 2);
  EXPECT_EQ(text.rfind("{\"status\":", 0), 0u) << text;
  EXPECT_LT(text.find("\"tick\""), text.find("\"clients\"")) << text;
  h.faulted = false;
  EXPECT_EQ(Json::parse(healthBody(h))["status"], "ok");
}

TEST(JsonBodies, ErrorMessagesKeepEveryCharacter) {
  // Quotes, backslashes, control characters and UTF-8 text (what a path or an Origin may hold).
  const std::string message = "no such file: /caf\xC3\xA9/\xE6\x97\xA5 \"q\" a\\b \x01\t\n\x7f";
  const std::string text = errorBody(message);
  const Json body = Json::parse(text);
  ASSERT_TRUE(body.is_object());
  EXPECT_EQ(body.size(), 1u);
  EXPECT_EQ(body["error"], message);
  EXPECT_NE(text.find("\\u0001"), std::string::npos) << "a control character is escaped";
  EXPECT_NE(text.find("\\\"q\\\""), std::string::npos);
  EXPECT_EQ(text.find('\n'), std::string::npos) << "one line";
}

TEST(JsonBodies, InvalidUtf8IsReplacedNotThrown) {
  const std::string text = errorBody("bad \xFF\xFE byte");
  EXPECT_EQ(Json::parse(text)["error"], "bad \xEF\xBF\xBD\xEF\xBF\xBD byte");
}

TEST(JsonBodies, JsonRpcErrorsOfTheTransport) {
  const Json binary = Json::parse(binaryFrameReply());
  EXPECT_EQ(binary["jsonrpc"], "2.0");
  EXPECT_TRUE(binary.contains("id") && binary["id"].is_null());
  EXPECT_EQ(binary["error"]["code"], -32600);
  EXPECT_EQ(binary["error"]["message"], "binary frames are not JSON-RPC: send text");
  const Json busy = Json::parse(callsWaitingReply(16, 1024));
  EXPECT_EQ(busy["jsonrpc"], "2.0");
  EXPECT_TRUE(busy["id"].is_null());
  EXPECT_EQ(busy["error"]["code"], -32009);
  EXPECT_EQ(busy["error"]["message"],
            "too many calls waiting (16 per client, 1024 in all): try again");
}

}  // namespace
}  // namespace sot::web
