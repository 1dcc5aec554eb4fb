#include "http_router.hpp"

#include "static_files.hpp"

namespace sot::web {

namespace {

/// A refusal: `status` with {"error": message}, counted.
Routed refuse(int status, const std::string& message) {
  Routed r;
  r.response.status = status;
  r.response.header("Content-Type", "application/json");
  r.response.body = errorBody(message);
  r.response.refused = true;
  return r;
}

Routed respond(HttpResponse response) {
  Routed r;
  r.response = std::move(response);
  return r;
}

std::string pathOf(const std::string& resource) { return resource.substr(0, resource.find('?')); }

/// Every plain HTTP response: no content sniffing; HEAD gets the GET's headers, its length
/// included, without the body.
Routed finish(Routed routed, const HttpRequest& request) {
  HttpResponse& r = routed.response;
  r.header("X-Content-Type-Options", "nosniff");
  if (request.method == "HEAD" && !r.body.empty()) {
    r.header("Content-Length", std::to_string(r.body.size()));
    r.body.clear();
  }
  return routed;
}

}  // namespace

Routed HttpRouter::route(const HttpRequest& request) const {
  if (!origins_.hostAllowed(request.host)) {
    return finish(refuse(403, "Host header is not this server's"), request);
  }
  const std::string path = pathOf(request.resource);
  if (path == "/rpc") {
    if (request.method != "POST") return finish(refuse(405, "POST JSON-RPC to /rpc"), request);
    return finish(routeRpc(request), request);
  }
  if (request.method != "GET" && request.method != "HEAD") {
    return finish(refuse(405, request.method + " " + path), request);
  }
  if (path == "/health") return finish(health(), request);
  return finish(respond(serveStaticFile(sources_.staticDir, request)), request);
}

Routed HttpRouter::routeRpc(const HttpRequest& request) const {
  if (!origins_.originAllowed(request.origin, request.host)) {
    return refuse(403, "Origin " + request.origin + " is not allowed");
  }
  if (request.contentType.rfind("application/json", 0) != 0) {
    return refuse(415, "Content-Type must be application/json");
  }
  const std::string token = bearerToken(request.authorization);
  if (!token.empty() && !sources_.tokenMatches(token)) return refuse(401, "wrong token");
  Routed r;
  r.action = Routed::Action::Call;
  r.authenticated = !token.empty();
  return r;
}

Routed HttpRouter::health() const {
  HttpResponse r;
  r.header("Content-Type", "application/json");
  r.header("Cache-Control", "no-store");
  r.body = healthBody(sources_.health());
  return respond(std::move(r));
}

Routed HttpRouter::handshake(const HttpRequest& request, std::size_t clients,
                             std::size_t maxClients) const {
  if (!origins_.hostAllowed(request.host)) return refuse(403, "Host header is not this server's");
  if (!origins_.originAllowed(request.origin, request.host)) {
    return refuse(403, "Origin " + request.origin + " is not allowed");
  }
  const std::string& resource = request.resource;
  if (pathOf(resource) != "/api") return refuse(404, "WebSocket endpoint is /api");
  if (clients >= maxClients) {
    return refuse(503, "too many clients (at most " + std::to_string(maxClients) + ")");
  }
  Routed r;
  r.action = Routed::Action::Accept;
  const std::size_t q = resource.find('?');
  if (q == std::string::npos) return r;
  const std::string query = resource.substr(q + 1);
  // Given but empty or malformed is a wrong token, not an absent one.
  if (("&" + query).find("&token=") == std::string::npos) return r;
  const auto token = queryValue(query, "token");
  if (!token || !sources_.tokenMatches(*token)) return refuse(401, "wrong token");
  r.authenticated = true;
  return r;
}

HttpResponse HttpRouter::rpcReply(const std::string& reply) const {
  HttpResponse r;
  if (reply.empty()) {
    r.status = 204;
  } else {
    r.header("Content-Type", "application/json");
    r.header("Cache-Control", "no-store");
    r.body = reply;
  }
  r.header("X-Content-Type-Options", "nosniff");
  return r;
}

HttpResponse HttpRouter::callsWaiting() const {
  Routed r = refuse(503, "too many calls waiting: try again");
  r.response.header("X-Content-Type-Options", "nosniff");
  return std::move(r.response);
}

}  // namespace sot::web
