#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

// The API server: JSON-RPC over WebSocket (/api) and HTTP (POST /rpc), the dashboard's static
// files, GET /health. An adapter over api::Dispatcher; websocketpp stays in server.cpp.

namespace sot::api {
class Dispatcher;
}

namespace sot::web {

struct ServerOptions {
  std::string bind = "127.0.0.1";
  int port = 8080;  ///< 0: any free port (see Server::port())
  /// The dashboard's files; empty serves none.
  std::string staticDir;
  std::size_t maxMessageBytes = 1u << 20;
  std::size_t maxConnections = 64;  ///< WebSocket clients at once
  /// Origins allowed besides the server's own ("http://host:port").
  std::vector<std::string> allowedOrigins;
  /// Bytes a WebSocket client may have waiting to be sent: beyond, stream updates are dropped
  /// (the newest per subscription is kept) and counted.
  std::size_t sendBufferBytes = 1u << 20;
  /// A client whose buffer stays full this long is disconnected.
  double stuckSeconds = 5.0;
  /// The streaming timer's period.
  double streamTickSeconds = 0.001;
};

/// Counters, for /health and the benchmarks.
struct ServerStats {
  std::uint64_t clients = 0;
  std::uint64_t messagesSent = 0;
  std::uint64_t bytesSent = 0;
  std::uint64_t updatesDropped = 0;
  std::uint64_t disconnectedStuck = 0;
  std::uint64_t refused = 0;  ///< connections and requests refused (Host, Origin, limits)
};

class Server {
 public:
  Server(api::Dispatcher& dispatcher, ServerOptions options);
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;
  ~Server();

  /// Binds, listens and starts the server's thread. Throws sot::Error naming the address when
  /// it cannot bind.
  void start();
  /// Closes every connection and joins the thread. Idempotent.
  void stop();

  int port() const;
  /// "http://HOST:PORT/"
  std::string url() const;
  ServerStats stats() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace sot::web
