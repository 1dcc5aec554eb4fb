#pragma once

#include <cstddef>
#include <functional>
#include <string>

#include "http_message.hpp"
#include "http_rules.hpp"
#include "json_bodies.hpp"

// What the server answers to each HTTP request and WebSocket handshake, free of the transport:
// the checks in their documented order (docs/protocol.md, "HTTP refusals"), /health, /rpc,
// the static files and HEAD. The websocketpp unit only copies requests in and responses out.

namespace sot::web {

/// The decision on one request.
struct Routed {
  enum class Action {
    Respond,  ///< send `response`
    Call,     ///< run the request's body as JSON-RPC, then send rpcReply() of the result
    Accept,   ///< a WebSocket handshake that may proceed
  };
  Action action = Action::Respond;
  HttpResponse response;
  bool authenticated = false;  ///< Call, Accept: the token was given
};

class HttpRouter {
 public:
  struct Sources {
    std::string staticDir;  ///< empty: no files
    std::function<bool(const std::string&)> tokenMatches;
    std::function<Health()> health;
  };

  HttpRouter(Origins origins, Sources sources)
      : origins_(std::move(origins)), sources_(std::move(sources)) {}

  /// A plain HTTP request (not an upgrade).
  Routed route(const HttpRequest& request) const;
  /// A WebSocket handshake, given the clients connected and the limit.
  Routed handshake(const HttpRequest& request, std::size_t clients, std::size_t maxClients) const;

  /// The response to a POST /rpc once the dispatcher has answered (empty: notifications only).
  HttpResponse rpcReply(const std::string& reply) const;
  /// The response to a POST /rpc that the call thread cannot queue.
  HttpResponse callsWaiting() const;

 private:
  Routed routeRpc(const HttpRequest& request) const;
  Routed health() const;

  Origins origins_;
  Sources sources_;
};

}  // namespace sot::web
