// The only translation unit that includes websocketpp (it costs ~20 s and 1.5 GB to compile).
// The network thread runs Boost.Asio: it accepts, checks requests, serves files and streams
// subscriptions from a timer; it alone touches `peers` and sends. The call thread runs the
// JSON-RPC calls and hands their replies back to it. The control loop is reached only through
// the dispatcher (requests between ticks, watches for streams).
#include "server.hpp"

#include <sys/stat.h>

#include <api.hpp>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sot/error.hpp>
#include <sot/runtime.hpp>
#include <sstream>
#include <thread>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "call_worker.hpp"
#include "http_rules.hpp"

namespace sot::web {

namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;
using Status = websocketpp::http::status_code::value;

std::int64_t nowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

/// {"error": message}, the message kept to printable ASCII so that the JSON stays valid.
std::string jsonMessage(const std::string& message) {
  std::string out = "{\"error\": \"";
  for (const char c : message) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') out += '\\';
    out += (u < 0x20 || u >= 0x7f) ? '?' : c;
  }
  return out + "\"}";
}

/// Whether `file`, links resolved, is still inside `root`, links resolved: a link inside the
/// dashboard's folder must not serve what lies outside it.
bool insideRoot(const std::string& root, const std::string& file) {
  char* realRoot = ::realpath(root.c_str(), nullptr);
  char* realFile = ::realpath(file.c_str(), nullptr);
  const bool inside = realRoot != nullptr && realFile != nullptr &&
                      std::string(realFile).rfind(std::string(realRoot) + "/", 0) == 0;
  std::free(realRoot);
  std::free(realFile);
  return inside;
}

/// Calls of one client queued or running at once; beyond, a busy error.
constexpr int kCallsPerClient = 16;

/// One WebSocket client.
struct Peer {
  api::Client client;
  std::unique_ptr<api::Subscriptions> subscriptions;
  WriteBudget budget{0.0, 0.0};                 ///< set at open from the API options
  std::atomic<int> calls{0};                    ///< queued or running on the call thread
  std::map<std::int64_t, std::string> pending;  ///< the newest update per subscription, unsent
  std::int64_t fullSinceNs = 0;
  bool dropping = false;  ///< disconnected for being stuck: no more work for it
};

}  // namespace

struct Server::Impl {
  api::Dispatcher& dispatcher;
  ServerOptions options;
  bool loopback;
  Origins origins;
  WsServer ws;
  std::thread thread;
  int port = 0;
  std::map<Hdl, std::shared_ptr<Peer>, std::owner_less<Hdl>> peers;
  WsServer::timer_ptr timer;
  std::atomic<bool> running{false};
  bool streaming = false;  ///< some client has a subscription (network thread only)
  std::vector<std::pair<std::int64_t, std::string>> updates;  ///< scratch for the timer
  // Counters: written on the server's thread, read by stats().
  std::atomic<std::uint64_t> messagesSent{0}, bytesSent{0}, dropped{0}, stuck{0}, refused{0};
  std::atomic<std::uint64_t> clientCount{0};
  CallWorker calls{1024};
  /// HTTP writers' budgets, by remote address (WebSocket clients have theirs in Peer).
  std::mutex budgetsMutex;
  std::map<std::string, WriteBudget> budgets;

  Impl(api::Dispatcher& d, ServerOptions o)
      : dispatcher(d), options(std::move(o)), loopback(isLoopbackAddress(options.bind)) {}

  void setUp();
  bool validate(const Hdl& hdl);
  void onOpen(const Hdl& hdl);
  void onClose(const Hdl& hdl);
  void onMessage(const Hdl& hdl, const WsServer::message_ptr& msg);
  void onHttp(const Hdl& hdl);
  void route(const WsServer::connection_ptr& con);
  void serveRpc(const WsServer::connection_ptr& con);
  void serveFile(const WsServer::connection_ptr& con, const std::string& path);
  void serveHealth(const WsServer::connection_ptr& con);
  void scheduleStream();
  void stream();
  bool flush(const Hdl& hdl, Peer& peer, std::int64_t now);
  void reply(const Hdl& hdl, std::string text);
  void send(const Hdl& hdl, const std::string& text);
  bool refuse(const WsServer::connection_ptr& con, Status status, const std::string& message);
  bool takeHttpBudget(const std::string& remote);
};

bool Server::Impl::takeHttpBudget(const std::string& remote) {
  const std::lock_guard<std::mutex> lock(budgetsMutex);
  if (budgets.size() > 4096) budgets.clear();  // bounded: forgetting resets to a full burst
  const api::ApiOptions& o = dispatcher.options();
  auto it = budgets.try_emplace(remote, o.writesPerSecond, o.writeBurst).first;
  return it->second.take(nowNs());
}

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

bool Server::Impl::refuse(const WsServer::connection_ptr& con, Status status,
                          const std::string& message) {
  ++refused;
  con->set_status(status);
  con->append_header("Content-Type", "application/json");
  con->set_body(jsonMessage(message));
  return false;
}

bool Server::Impl::validate(const Hdl& hdl) {
  const auto con = ws.get_con_from_hdl(hdl);
  if (!origins.hostAllowed(con->get_request_header("Host"))) {
    return refuse(con, websocketpp::http::status_code::forbidden,
                  "Host header is not this server's");
  }
  if (!origins.originAllowed(con->get_request_header("Origin"), con->get_request_header("Host"))) {
    return refuse(con, websocketpp::http::status_code::forbidden,
                  "Origin " + con->get_request_header("Origin") + " is not allowed");
  }
  const std::string resource = con->get_resource();
  if (resource.substr(0, resource.find('?')) != "/api") {
    return refuse(con, websocketpp::http::status_code::not_found, "WebSocket endpoint is /api");
  }
  if (peers.size() >= options.maxConnections) {
    return refuse(con, websocketpp::http::status_code::service_unavailable,
                  "too many clients (at most " + std::to_string(options.maxConnections) + ")");
  }
  const std::size_t q = resource.find('?');
  bool authenticated = false;
  if (q != std::string::npos) {
    const std::string query = resource.substr(q + 1);
    const bool given = ("&" + query).find("&token=") != std::string::npos;
    const auto token = queryValue(query, "token");
    if (given) {
      if (!token || !dispatcher.tokenMatches(*token)) {
        return refuse(con, websocketpp::http::status_code::unauthorized, "wrong token");
      }
      authenticated = true;
    }
  }
  auto peer = std::make_shared<Peer>();
  peer->client.authenticated = authenticated;
  peers[hdl] = peer;
  return true;
}

void Server::Impl::onOpen(const Hdl& hdl) {
  const auto it = peers.find(hdl);
  if (it == peers.end()) return;
  Peer& peer = *it->second;
  peer.subscriptions = dispatcher.newSubscriptions();
  peer.client.subscriptions = peer.subscriptions.get();
  const api::ApiOptions& o = dispatcher.options();
  peer.budget = WriteBudget(o.writesPerSecond, o.writeBurst);
  Peer* raw = &peer;
  peer.client.writeAllowed = [raw] { return raw->budget.take(nowNs()); };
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
    send(
        hdl,
        R"({"jsonrpc": "2.0", "error": {"code": -32600, "message": "binary frames are not JSON-RPC: send text"}, "id": null})");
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
    send(
        hdl,
        R"({"jsonrpc": "2.0", "error": {"code": -32009, "message": "too many calls waiting (16 per client, 1024 in all): try again"}, "id": null})");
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
  route(con);
  // HEAD: the headers of the GET, its length included, without the body.
  if (con->get_request().get_method() == "HEAD" && !con->get_response().get_body().empty()) {
    const std::string length = std::to_string(con->get_response().get_body().size());
    con->set_body("");
    con->replace_header("Content-Length", length);
  }
}

void Server::Impl::route(const WsServer::connection_ptr& con) {
  con->append_header("X-Content-Type-Options", "nosniff");
  if (!origins.hostAllowed(con->get_request_header("Host"))) {
    refuse(con, websocketpp::http::status_code::forbidden, "Host header is not this server's");
    return;
  }
  const std::string method = con->get_request().get_method();
  const std::string resource = con->get_resource();
  const std::string path = resource.substr(0, resource.find('?'));
  if (path == "/rpc") {
    if (method != "POST") {
      refuse(con, websocketpp::http::status_code::method_not_allowed, "POST JSON-RPC to /rpc");
      return;
    }
    serveRpc(con);
    return;
  }
  if (method != "GET" && method != "HEAD") {
    refuse(con, websocketpp::http::status_code::method_not_allowed, method + " " + path);
    return;
  }
  if (path == "/health") {
    serveHealth(con);
    return;
  }
  serveFile(con, resource);
}

void Server::Impl::serveRpc(const WsServer::connection_ptr& con) {
  if (!origins.originAllowed(con->get_request_header("Origin"), con->get_request_header("Host"))) {
    refuse(con, websocketpp::http::status_code::forbidden,
           "Origin " + con->get_request_header("Origin") + " is not allowed");
    return;
  }
  const std::string type = con->get_request_header("Content-Type");
  if (type.rfind("application/json", 0) != 0) {
    refuse(con, websocketpp::http::status_code::unsupported_media_type,
           "Content-Type must be application/json");
    return;
  }
  api::Client client;
  const std::string token = bearerToken(con->get_request_header("Authorization"));
  if (!token.empty() && !dispatcher.tokenMatches(token)) {
    refuse(con, websocketpp::http::status_code::unauthorized, "wrong token");
    return;
  }
  client.authenticated = !token.empty();
  websocketpp::lib::asio::error_code aec;
  const std::string remote = con->get_raw_socket().remote_endpoint(aec).address().to_string();
  client.writeAllowed = [this, remote] { return takeHttpBudget(remote); };
  // Answered from the call thread, sent from this one.
  con->defer_http_response();
  const bool queued = calls.post([this, con, client, body = con->get_request_body()]() mutable {
    std::string reply = dispatcher.handle(body, client);
    boost::asio::post(ws.get_io_service(), [con, reply = std::move(reply)] {
      if (reply.empty()) {
        con->set_status(websocketpp::http::status_code::no_content);
      } else {
        con->set_status(websocketpp::http::status_code::ok);
        con->append_header("Content-Type", "application/json");
        con->append_header("Cache-Control", "no-store");
        con->set_body(reply);
      }
      con->send_http_response();
    });
  });
  if (!queued) {
    refuse(con, websocketpp::http::status_code::service_unavailable,
           "too many calls waiting: try again");
    con->send_http_response();
  }
}

void Server::Impl::serveHealth(const WsServer::connection_ptr& con) {
  const RuntimeStatus st = dispatcher.runtime().status();
  std::ostringstream body;
  body << "{\"status\": \"" << (st.faulted ? "faulted" : "ok") << "\", \"state\": \""
       << runStateName(st.state) << "\", \"tick\": " << st.tick
       << ", \"clients\": " << clientCount.load() << ", \"updates_dropped\": " << dropped.load()
       << ", \"disconnected_stuck\": " << stuck.load() << "}";
  con->set_status(websocketpp::http::status_code::ok);
  con->append_header("Content-Type", "application/json");
  con->append_header("Cache-Control", "no-store");
  con->set_body(body.str());
}

void Server::Impl::serveFile(const WsServer::connection_ptr& con, const std::string& resource) {
  const auto file =
      options.staticDir.empty() ? std::nullopt : staticFilePath(options.staticDir, resource);
  struct stat info {};
  if (!file || !insideRoot(options.staticDir, *file) || ::stat(file->c_str(), &info) != 0 ||
      !S_ISREG(info.st_mode)) {
    con->set_status(websocketpp::http::status_code::not_found);
    con->append_header("Content-Type", "application/json");
    con->set_body(jsonMessage("no such file: " + resource.substr(0, 200)));
    return;
  }
  const std::string etag = "\"" + std::to_string(info.st_size) + "-" +
                           std::to_string(static_cast<long long>(info.st_mtime)) + "\"";
  con->append_header("ETag", etag);
  con->append_header("Cache-Control", "no-cache");  // revalidate: cheap with the ETag
  if (con->get_request_header("If-None-Match") == etag) {
    con->set_status(websocketpp::http::status_code::not_modified);
    return;
  }
  con->set_status(websocketpp::http::status_code::ok);
  con->append_header("Content-Type", contentType(*file));
  if (con->get_request().get_method() == "HEAD") {
    con->append_header("Content-Length", std::to_string(info.st_size));
    return;
  }
  std::ifstream in(*file, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  con->set_body(content.str());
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
  const std::int64_t now = nowNs();
  std::vector<Hdl> stuckPeers;
  streaming = false;
  for (auto& [hdl, peer] : peers) {
    if (peer->dropping) continue;
    // Every client is polled: runtime.fault reaches those without subscriptions too.
    if (peer->subscriptions) {
      streaming = streaming || !peer->subscriptions->empty();
      updates.clear();
      peer->subscriptions->poll(now, updates);
      for (auto& [id, text] : updates) {
        auto& slot = peer->pending[id];  // the newest per subscription
        if (!slot.empty()) ++dropped;
        slot = std::move(text);
      }
    }
    if (flush(hdl, *peer, now)) stuckPeers.push_back(hdl);
  }
  // Terminating calls onClose at once, which erases from `peers`: not while iterating it.
  for (const Hdl& hdl : stuckPeers) {
    websocketpp::lib::error_code ec;
    const auto con = ws.get_con_from_hdl(hdl, ec);
    if (!ec) con->terminate(websocketpp::error::make_error_code(websocketpp::error::general));
  }
}

bool Server::Impl::flush(const Hdl& hdl, Peer& peer, std::int64_t now) {
  websocketpp::lib::error_code ec;
  const auto con = ws.get_con_from_hdl(hdl, ec);
  if (ec) return false;
  // Checked for every client, streaming or not: replies fill a buffer too.
  if (con->get_buffered_amount() > options.sendBufferBytes) {
    if (peer.fullSinceNs == 0) peer.fullSinceNs = now;
    if (static_cast<double>(now - peer.fullSinceNs) * 1e-9 <= options.stuckSeconds) return false;
    // A close frame would queue behind the full buffer: the connection is dropped at once.
    ++stuck;
    peer.pending.clear();
    peer.dropping = true;
    return true;
  }
  peer.fullSinceNs = 0;
  for (auto& [id, text] : peer.pending) send(hdl, text);
  peer.pending.clear();
  return false;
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
  s.origins = Origins::forServer(s.options.bind, s.port, s.loopback, s.options.allowedOrigins);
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
  st.updatesDropped = impl_->dropped;
  st.disconnectedStuck = impl_->stuck;
  st.refused = impl_->refused;
  return st;
}

}  // namespace sot::web
