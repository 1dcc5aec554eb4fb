#pragma once

#include <chrono>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

// Real network clients for the server tests: HTTP over a plain socket (so that malformed
// requests can be sent too) and a WebSocket client (websocketpp, in ws_client.cpp only).

namespace sot::test {

struct HttpResponse {
  int status = 0;
  std::map<std::string, std::string> headers;  ///< names lower-cased
  std::string body;
};

/// Sends `raw` as is to 127.0.0.1:port and reads the response until the server closes.
HttpResponse rawHttp(int port, const std::string& raw);
/// A well-formed request; Host is 127.0.0.1:port unless `headers` gives one.
HttpResponse http(int port, const std::string& method, const std::string& path,
                  const std::map<std::string, std::string>& headers = {},
                  const std::string& body = "");
/// POST /rpc with a JSON body, and the token when not empty.
HttpResponse rpc(int port, const std::string& body, const std::string& token = "");

/// A WebSocket client on its own thread; received text messages are queued.
class WsClient {
 public:
  /// Connects to ws://127.0.0.1:port + resource with extra handshake headers. Check
  /// connected(), or handshakeStatus() for the HTTP status of a refusal.
  WsClient(int port, const std::string& resource,
           const std::map<std::string, std::string>& headers = {});
  ~WsClient();
  WsClient(const WsClient&) = delete;
  WsClient& operator=(const WsClient&) = delete;

  bool connected() const;
  int handshakeStatus() const;
  void send(const std::string& text);
  /// The next message, waiting up to `timeout`.
  std::optional<std::string> receive(std::chrono::milliseconds timeout);
  /// The next message that is the reply with this id (notifications in between are kept).
  std::optional<std::string> reply(int id, std::chrono::milliseconds timeout);
  /// Every queued message, without waiting.
  std::vector<std::string> drain();
  bool closedByServer() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::test

namespace sot::test {

/// A WebSocket client on a bare socket with a tiny receive buffer that sends what it is told
/// and never reads: the slow client a server must survive.
class StalledWsClient {
 public:
  /// Connects and completes the handshake on /api (the 101 status is the one thing read).
  explicit StalledWsClient(int port);
  ~StalledWsClient();
  bool upgraded() const { return upgraded_; }
  /// Sends one masked text frame.
  void send(const std::string& text);
  /// Whether the server closed the connection (probes without reading data).
  bool closedByServer();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool upgraded_ = false;
};

}  // namespace sot::test
