// The only translation unit that includes websocketpp (it costs ~20 s and 1.5 GB to compile):
// the endpoint and thin handlers that copy requests into the transport-free rules
// (http_router, static_files, streaming) and their answers back out.
// The network thread runs Boost.Asio: it accepts, routes requests and streams subscriptions
// from a timer; it alone touches `peers` and sends. The call thread runs the JSON-RPC calls and
// hands their replies back to it. The control loop is reached only through the dispatcher
// (requests between ticks, watches for streams).
#include "server.hpp"

#include <algorithm>
#include <api.hpp>
#include <atomic>
#include <chrono>
#include <map>
#include <optional>
#include <sot/error.hpp>
#include <sot/runtime.hpp>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "call_worker.hpp"
#include "http_router.hpp"
#include "json_bodies.hpp"
#include "streaming.hpp"

namespace sot::web {

namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Connection = WsServer::connection_ptr;

/// Calls of one client queued or running at once; beyond, a busy error.
constexpr int kCallsPerClient = 16;
/// Calls of all clients waiting for the call thread.
constexpr std::size_t kCallsInAll = 1024;

HttpRequest requestOf(const Connection& con) {
  HttpRequest r;
  r.method = con->get_request().get_method();
  r.resource = con->get_resource();
  r.host = con->get_request_header("Host");
  r.origin = con->get_request_header("Origin");
  r.contentType = con->get_request_header("Content-Type");
  r.authorization = con->get_request_header("Authorization");
  r.ifNoneMatch = con->get_request_header("If-None-Match");
  return r;
}

/// The body first: websocketpp sets Content-Length from it, and removes it for an empty one
/// (a HEAD response names the GET's length in its headers).
void writeResponse(const Connection& con, const HttpResponse& r) {
  con->set_status(static_cast<websocketpp::http::status_code::value>(r.status));
  con->set_body(r.body);
  for (const auto& [name, value] : r.headers) con->replace_header(name, value);
}

}  // namespace

struct Server::Impl {
  api::Dispatcher& dispatcher;
  ServerOptions options;
  std::optional<HttpRouter> router;  ///< made by start(): the names it answers to need the port
  WsServer ws;
  std::thread thread;
  int port = 0;
  std::map<Hdl, std::shared_ptr<Peer>, std::owner_less<Hdl>> peers;
  WsServer::timer_ptr timer;
  std::atomic<bool> running{false};
  bool streaming = false;  ///< some client has a subscription (network thread only)
  Streamer streamer;
  // Counters: written on the server's thread, read by stats().
  std::atomic<std::uint64_t> messagesSent{0}, bytesSent{0}, refused{0}, clientCount{0};
  CallWorker calls{kCallsInAll};
  HttpBudgets httpBudgets;

  Impl(api::Dispatcher& d, ServerOptions o)
      : dispatcher(d),
        options(std::move(o)),
        streamer({options.sendBufferBytes, options.stuckSeconds}),
        httpBudgets(d.options().writesPerSecond, d.options().writeBurst) {}

  void setUp();
  HttpRouter makeRouter() const;
  bool validate(const Hdl& hdl);
  void onOpen(const Hdl& hdl);
  void onClose(const Hdl& hdl);
  void onMessage(const Hdl& hdl, const WsServer::message_ptr& msg);
  void onHttp(const Hdl& hdl);
  void runCall(const Connection& con, bool authenticated);
  void respond(const Connection& con, const HttpResponse& r);
  void scheduleStream();
  void stream();
  void reply(const Hdl& hdl, std::string text);
  void send(const Hdl& hdl, const std::string& text);
};

void Server::Impl::setUp() {
  ws.clear_access_channels(websocketpp::log::alevel::all);
  ws.clear_error_channels(websocketpp::log::elevel::all);
  ws.init_asio();
  ws.set_reuse_addr(true);
  ws.set_user_agent("sot");
  ws.set_max_message_size(options.maxMessageBytes);
  ws.set_max_http_body_size(options.maxMessageBytes);
  ws.set_validate_handler([this](const Hdl& h) { return validate(h); });
  ws.set_open_handler([this](const Hdl& h) { onOpen(h); });
  ws.set_close_handler([this](const Hdl& h) { onClose(h); });
  // A handshake that fails after validate() must free its place too.
  ws.set_fail_handler([this](const Hdl& h) { onClose(h); });
  ws.set_message_handler([this](const Hdl& h, const WsServer::message_ptr& m) { onMessage(h, m); });
  ws.set_http_handler([this](const Hdl& h) { onHttp(h); });
}

HttpRouter Server::Impl::makeRouter() const {
  HttpRouter::Sources sources;
  sources.staticDir = options.staticDir;
  sources.tokenMatches = [this](const std::string& t) { return dispatcher.tokenMatches(t); };
  sources.health = [this] {
    const RuntimeStatus st = dispatcher.runtime().status();
    Health h;
    h.faulted = st.faulted;
    h.state = runStateName(st.state);
    h.tick = st.tick;
    h.clients = clientCount;
    h.updatesDropped = streamer.dropped();
    h.disconnectedStuck = streamer.stuck();
    return h;
  };
  Origins origins = Origins::forServer(options.bind, port, isLoopbackAddress(options.bind),
                                       options.allowedOrigins);
  return HttpRouter(std::move(origins), std::move(sources));
}

void Server::Impl::respond(const Connection& con, const HttpResponse& r) {
  if (r.refused) ++refused;
  writeResponse(con, r);
}

bool Server::Impl::validate(const Hdl& hdl) {
  const auto con = ws.get_con_from_hdl(hdl);
  const Routed routed = router->handshake(requestOf(con), peers.size(), options.maxConnections);
  if (routed.action != Routed::Action::Accept) {
    respond(con, routed.response);
    return false;
  }
  auto peer = std::make_shared<Peer>();
  peer->client.authenticated = routed.authenticated;
  peers[hdl] = peer;
  return true;
}

void Server::Impl::onOpen(const Hdl& hdl) {
  const auto it = peers.find(hdl);
  if (it == peers.end()) return;
  it->second->open(dispatcher);
  clientCount = peers.size();
}

void Server::Impl::onClose(const Hdl& hdl) {
  const auto it = peers.find(hdl);
  if (it == peers.end()) return;
  std::shared_ptr<Peer> gone = std::move(it->second);
  peers.erase(it);
  clientCount = peers.size();
  // Stopping its watches waits for the loop: on the call thread, not on the one that streams.
  if (!calls.post([gone]() mutable { gone.reset(); })) gone.reset();
}

void Server::Impl::onMessage(const Hdl& hdl, const WsServer::message_ptr& msg) {
  const auto it = peers.find(hdl);
  if (it == peers.end()) return;
  if (msg->get_opcode() != websocketpp::frame::opcode::text) {
    send(hdl, binaryFrameReply());
    return;
  }
  const std::shared_ptr<Peer> peer = it->second;
  const bool room = peer->calls.fetch_add(1) < kCallsPerClient;
  const bool queued = room && calls.post([this, hdl, peer, request = msg->get_payload()] {
    std::string answer = dispatcher.handle(request, peer->client);
    --peer->calls;
    if (!answer.empty()) reply(hdl, std::move(answer));
  });
  if (!queued) {
    --peer->calls;
    send(hdl, callsWaitingReply(kCallsPerClient, kCallsInAll));
  }
}

void Server::Impl::reply(const Hdl& hdl, std::string text) {
  // Sent from the network thread, in order with everything else it sends.
  boost::asio::post(ws.get_io_service(), [this, hdl, text = std::move(text)] { send(hdl, text); });
}

void Server::Impl::send(const Hdl& hdl, const std::string& text) {
  websocketpp::lib::error_code ec;
  ws.send(hdl, text, websocketpp::frame::opcode::text, ec);
  if (ec) return;
  ++messagesSent;
  bytesSent += text.size();
}

void Server::Impl::onHttp(const Hdl& hdl) {
  const auto con = ws.get_con_from_hdl(hdl);
  const Routed routed = router->route(requestOf(con));
  if (routed.action == Routed::Action::Call) {
    runCall(con, routed.authenticated);
  } else {
    respond(con, routed.response);
  }
}

void Server::Impl::runCall(const Connection& con, bool authenticated) {
  api::Client client;
  client.authenticated = authenticated;
  websocketpp::lib::asio::error_code aec;
  const std::string remote = con->get_raw_socket().remote_endpoint(aec).address().to_string();
  client.writeAllowed = [this, remote] { return httpBudgets.take(remote, steadyNowNs()); };
  // Answered from the call thread, sent from this one.
  con->defer_http_response();
  const bool queued = calls.post([this, con, client, body = con->get_request_body()]() mutable {
    HttpResponse r = router->rpcReply(dispatcher.handle(body, client));
    boost::asio::post(ws.get_io_service(), [con, r = std::move(r)] {
      writeResponse(con, r);
      con->send_http_response();
    });
  });
  if (!queued) {
    respond(con, router->callsWaiting());
    con->send_http_response();
  }
}

void Server::Impl::scheduleStream() {
  // Every period while something streams; ten times slower when only the stuck check runs.
  const double seconds = streaming ? options.streamTickSeconds : 10.0 * options.streamTickSeconds;
  const auto ms = static_cast<long>(std::max(1.0, seconds * 1e3));
  timer = ws.set_timer(ms, [this](const websocketpp::lib::error_code& ec) {
    if (ec || !running) return;
    try {
      stream();
    } catch (const std::exception&) {
      // Out of memory building an update: skip this round; the next one retries.
    }
    scheduleStream();
  });
}

void Server::Impl::stream() {
  const std::int64_t now = steadyNowNs();
  std::vector<Hdl> stuckPeers;
  streaming = false;
  for (auto& [hdl, peer] : peers) {
    if (peer->dropping) continue;
    if (streamer.collect(*peer, now)) streaming = true;
    websocketpp::lib::error_code ec;
    const auto con = ws.get_con_from_hdl(hdl, ec);
    if (ec) continue;
    // Checked for every client, streaming or not: replies fill a buffer too.
    const Hdl target = hdl;
    if (streamer.flush(*peer, con->get_buffered_amount(), now,
                       [this, &target](const std::string& text) { send(target, text); })) {
      stuckPeers.push_back(hdl);
    }
  }
  // Terminating calls onClose at once, which erases from `peers`: not while iterating it.
  for (const Hdl& hdl : stuckPeers) {
    websocketpp::lib::error_code ec;
    const auto con = ws.get_con_from_hdl(hdl, ec);
    if (!ec) con->terminate(websocketpp::error::make_error_code(websocketpp::error::general));
  }
}

Server::Server(api::Dispatcher& dispatcher, ServerOptions options)
    : impl_(std::make_unique<Impl>(dispatcher, std::move(options))) {}

Server::~Server() { stop(); }

void Server::start() {
  Impl& s = *impl_;
  s.setUp();
  boost::system::error_code aec;
  const auto address = boost::asio::ip::make_address(s.options.bind, aec);
  if (aec) {
    throw Error(ErrorCode::InvalidArgument, "--bind " + s.options.bind + ": " + aec.message());
  }
  websocketpp::lib::error_code ec;
  s.ws.listen(boost::asio::ip::tcp::endpoint(address, static_cast<unsigned short>(s.options.port)),
              ec);
  if (ec) {
    throw Error(ErrorCode::InvalidArgument, "cannot listen on " + s.options.bind + ":" +
                                                std::to_string(s.options.port) + ": " +
                                                ec.message());
  }
  s.port = s.ws.get_local_endpoint(aec).port();
  s.router.emplace(s.makeRouter());
  s.ws.start_accept(ec);
  s.running = true;
  s.calls.start();
  s.scheduleStream();
  s.thread = std::thread([&s] {
    // A handler that throws ends run(); the server goes on serving the others.
    for (;;) {
      try {
        s.ws.run();
        return;
      } catch (const std::exception&) {
      }
    }
  });
}

void Server::stop() {
  Impl& s = *impl_;
  if (!s.running.exchange(false)) return;
  s.calls.stop(CallWorker::Queued::Drop);  // a queued step could take minutes
  boost::asio::post(s.ws.get_io_service(), [&s] {
    websocketpp::lib::error_code ec;
    s.ws.stop_listening(ec);
    if (s.timer) s.timer->cancel();
    for (auto& [hdl, peer] : s.peers) {
      s.ws.close(hdl, websocketpp::close::status::going_away, "server stopping", ec);
    }
  });
  // Give the closes a moment, then end the loop whatever the clients do.
  for (int i = 0; i < 100 && s.clientCount > 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  s.ws.stop();
  if (s.thread.joinable()) s.thread.join();
  s.peers.clear();
}

int Server::port() const { return impl_->port; }

std::string Server::url() const {
  const std::string& b = impl_->options.bind;
  const std::string host = b.find(':') != std::string::npos ? "[" + b + "]" : b;
  return "http://" + host + ":" + std::to_string(impl_->port) + "/";
}

ServerStats Server::stats() const {
  ServerStats st;
  st.clients = impl_->clientCount;
  st.messagesSent = impl_->messagesSent;
  st.bytesSent = impl_->bytesSent;
  st.updatesDropped = impl_->streamer.dropped();
  st.disconnectedStuck = impl_->streamer.stuck();
  st.refused = impl_->refused;
  return st;
}

}  // namespace sot::web
