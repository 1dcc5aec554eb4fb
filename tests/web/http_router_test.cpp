// What the server answers to each request and handshake, decided without a socket.
#include <gtest/gtest.h>

#include <http_router.hpp>
#include <nlohmann/json.hpp>

#include "temp_folder.hpp"

namespace sot::web {
namespace {

using Json = nlohmann::json;

class Router : public ::testing::Test {
 protected:
  Router()
      : router_(Origins::forServer("127.0.0.1", 8080, true, {}),
                {site_.path(), [](const std::string& t) { return t == "secret"; },
                 [this] { return health_; }}) {
    site_.write("index.html", "<p>hello</p>");
    health_.state = "running";
    health_.tick = 42;
    health_.clients = 2;
    health_.updatesDropped = 5;
  }

  static HttpRequest request(const std::string& method, const std::string& resource) {
    HttpRequest r;
    r.method = method;
    r.resource = resource;
    r.host = "localhost:8080";
    return r;
  }
  static HttpRequest rpc() {
    HttpRequest r = request("POST", "/rpc");
    r.contentType = "application/json";
    return r;
  }
  /// A refusal: its status, a JSON body with the message, counted.
  static void expectRefused(const Routed& r, int status, const std::string& message) {
    EXPECT_EQ(r.action, Routed::Action::Respond);
    EXPECT_EQ(r.response.status, status);
    EXPECT_TRUE(r.response.refused);
    EXPECT_EQ(r.response.headerValue("Content-Type"), "application/json");
    EXPECT_EQ(Json::parse(r.response.body), Json({{"error", message}}));
  }

  TempFolder site_;
  Health health_;
  HttpRouter router_;
};

TEST_F(Router, HealthAsJsonAndItsHead) {
  const Routed get = router_.route(request("GET", "/health?x=1"));
  EXPECT_EQ(get.action, Routed::Action::Respond);
  EXPECT_EQ(get.response.status, 200);
  EXPECT_FALSE(get.response.refused);
  EXPECT_EQ(get.response.headerValue("Content-Type"), "application/json");
  EXPECT_EQ(get.response.headerValue("Cache-Control"), "no-store");
  EXPECT_EQ(get.response.headerValue("X-Content-Type-Options"), "nosniff");
  const Json body = Json::parse(get.response.body);
  EXPECT_EQ(body, Json({{"status", "ok"},
                        {"state", "running"},
                        {"tick", 42},
                        {"clients", 2},
                        {"updates_dropped", 5},
                        {"disconnected_stuck", 0}}));
  health_.faulted = true;
  EXPECT_EQ(Json::parse(router_.route(request("GET", "/health")).response.body)["status"],
            "faulted");
  const Routed head = router_.route(request("HEAD", "/health"));
  EXPECT_EQ(head.response.status, 200);
  EXPECT_TRUE(head.response.body.empty());
  EXPECT_EQ(head.response.headerValue("Content-Length"),
            std::to_string(router_.route(request("GET", "/health")).response.body.size()));
}

TEST_F(Router, FilesAndMethods) {
  const Routed index = router_.route(request("GET", "/"));
  EXPECT_EQ(index.response.status, 200);
  EXPECT_EQ(index.response.body, "<p>hello</p>");
  EXPECT_EQ(index.response.headerValue("X-Content-Type-Options"), "nosniff");
  const Routed missing = router_.route(request("HEAD", "/nope.js"));
  EXPECT_EQ(missing.response.status, 404);
  EXPECT_TRUE(missing.response.body.empty());
  EXPECT_FALSE(missing.response.refused);
  expectRefused(router_.route(request("DELETE", "/index.html?a")), 405, "DELETE /index.html");
  expectRefused(router_.route(request("GET", "/rpc")), 405, "POST JSON-RPC to /rpc");
  HttpRequest foreign = request("GET", "/health");
  foreign.host = "evil.example:8080";
  expectRefused(router_.route(foreign), 403, "Host header is not this server's");
  // A refused HEAD: the GET's headers, Content-Length included, and no body.
  const Routed head = router_.route(request("HEAD", "/rpc"));
  EXPECT_EQ(head.response.status, 405);
  EXPECT_TRUE(head.response.body.empty());
  EXPECT_EQ(head.response.headerValue("Content-Length"),
            std::to_string(std::string("{\"error\":\"POST JSON-RPC to /rpc\"}").size()));
}

TEST_F(Router, RpcIsCheckedInTheDocumentedOrder) {
  const Routed anonymous = router_.route(rpc());
  EXPECT_EQ(anonymous.action, Routed::Action::Call);
  EXPECT_FALSE(anonymous.authenticated);
  HttpRequest r = rpc();
  r.contentType = "application/json; charset=utf-8";
  r.authorization = "Bearer secret";
  r.origin = "http://127.0.0.1:8080";
  const Routed writer = router_.route(r);
  EXPECT_EQ(writer.action, Routed::Action::Call);
  EXPECT_TRUE(writer.authenticated);
  // Host, method, Origin, Content-Type, token: each refusal wins over the ones after it.
  r.authorization = "Bearer wrong";
  expectRefused(router_.route(r), 401, "wrong token");
  r.contentType = "text/plain";
  expectRefused(router_.route(r), 415, "Content-Type must be application/json");
  r.origin = "http://evil.example";
  expectRefused(router_.route(r), 403, "Origin http://evil.example is not allowed");
  r.method = "PUT";
  expectRefused(router_.route(r), 405, "POST JSON-RPC to /rpc");
  r.host = "evil.example:8080";
  expectRefused(router_.route(r), 403, "Host header is not this server's");
}

TEST_F(Router, RpcReplies) {
  const HttpResponse none = router_.rpcReply("");
  EXPECT_EQ(none.status, 204);
  EXPECT_TRUE(none.body.empty());
  EXPECT_EQ(none.headerValue("X-Content-Type-Options"), "nosniff");
  const std::string answer = R"({"id":1,"jsonrpc":"2.0","result":{}})";
  const HttpResponse one = router_.rpcReply(answer);
  EXPECT_EQ(one.status, 200);
  EXPECT_EQ(one.body, answer);
  EXPECT_EQ(one.headerValue("Content-Type"), "application/json");
  EXPECT_EQ(one.headerValue("Cache-Control"), "no-store");
  const HttpResponse busy = router_.callsWaiting();
  EXPECT_EQ(busy.status, 503);
  EXPECT_TRUE(busy.refused);
  EXPECT_EQ(Json::parse(busy.body)["error"], "too many calls waiting: try again");
}

TEST_F(Router, WebSocketHandshakes) {
  const Routed plain = router_.handshake(request("GET", "/api"), 0, 64);
  EXPECT_EQ(plain.action, Routed::Action::Accept);
  EXPECT_FALSE(plain.authenticated);
  EXPECT_FALSE(plain.response.refused);
  EXPECT_TRUE(router_.handshake(request("GET", "/api?token=secret"), 63, 64).authenticated);
  EXPECT_TRUE(router_.handshake(request("GET", "/api?a=1&token=secr%65t"), 0, 64).authenticated);
  EXPECT_FALSE(router_.handshake(request("GET", "/api?tokens=x"), 0, 64).authenticated);
  for (const char* wrong : {"/api?token=nope", "/api?token=", "/api?token=%zz"}) {
    expectRefused(router_.handshake(request("GET", wrong), 0, 64), 401, "wrong token");
  }
  expectRefused(router_.handshake(request("GET", "/api?token=secret"), 64, 64), 503,
                "too many clients (at most 64)");
  expectRefused(router_.handshake(request("GET", "/ws"), 64, 64), 404,
                "WebSocket endpoint is /api");
  HttpRequest foreign = request("GET", "/ws");
  foreign.origin = "http://evil.example";
  expectRefused(router_.handshake(foreign, 64, 64), 403,
                "Origin http://evil.example is not allowed");
  foreign.host = "evil.example:8080";
  expectRefused(router_.handshake(foreign, 64, 64), 403, "Host header is not this server's");
  EXPECT_EQ(router_.handshake(foreign, 0, 64).response.headerValue("X-Content-Type-Options"), "")
      << "a refused handshake carries no nosniff header";
}

TEST_F(Router, AnOriginWithAnyCharacterIsQuotedExactly) {
  HttpRequest r = rpc();
  r.origin = "http://\xC3\xA9vil.example\x01\"";
  expectRefused(router_.route(r), 403, "Origin " + r.origin + " is not allowed");
}

}  // namespace
}  // namespace sot::web
