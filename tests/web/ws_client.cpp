// The tests' only websocketpp unit.
#include <condition_variable>
#include <deque>
#include <mutex>
#include <thread>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "net_clients.hpp"

namespace sot::test {

using Client = websocketpp::client<websocketpp::config::asio_client>;

struct WsClient::Impl {
  Client client;
  websocketpp::connection_hdl hdl;
  std::thread thread;
  std::mutex mutex;
  std::condition_variable cv;
  std::deque<std::string> messages;
  bool open = false, done = false, closed = false;
  int status = 0;
};

WsClient::WsClient(int port, const std::string& resource,
                   const std::map<std::string, std::string>& headers)
    : impl_(std::make_unique<Impl>()) {
  Impl& s = *impl_;
  s.client.clear_access_channels(websocketpp::log::alevel::all);
  s.client.clear_error_channels(websocketpp::log::elevel::all);
  s.client.init_asio();
  s.client.set_open_handler([&s](const websocketpp::connection_hdl&) {
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.open = s.done = true;
    s.cv.notify_all();
  });
  s.client.set_fail_handler([&s](const websocketpp::connection_hdl& h) {
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.status = s.client.get_con_from_hdl(h)->get_response().get_status_code();
    s.done = true;
    s.cv.notify_all();
  });
  s.client.set_close_handler([&s](const websocketpp::connection_hdl&) {
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.closed = true;
    s.cv.notify_all();
  });
  s.client.set_message_handler([&s](const websocketpp::connection_hdl&, Client::message_ptr m) {
    const std::lock_guard<std::mutex> lock(s.mutex);
    s.messages.push_back(m->get_payload());
    s.cv.notify_all();
  });
  websocketpp::lib::error_code ec;
  auto con = s.client.get_connection("ws://127.0.0.1:" + std::to_string(port) + resource, ec);
  if (ec) return;
  for (const auto& [k, v] : headers) con->append_header(k, v);
  s.hdl = con->get_handle();
  s.client.connect(con);
  s.thread = std::thread([&s] { s.client.run(); });
  std::unique_lock<std::mutex> lock(s.mutex);
  s.cv.wait_for(lock, std::chrono::seconds(5), [&s] { return s.done; });
}

WsClient::~WsClient() {
  Impl& s = *impl_;
  websocketpp::lib::error_code ec;
  if (s.open && !s.closed) s.client.close(s.hdl, websocketpp::close::status::normal, "", ec);
  s.client.stop();
  if (s.thread.joinable()) s.thread.join();
}

bool WsClient::connected() const { return impl_->open; }
int WsClient::handshakeStatus() const { return impl_->status; }

void WsClient::send(const std::string& text) {
  websocketpp::lib::error_code ec;
  impl_->client.send(impl_->hdl, text, websocketpp::frame::opcode::text, ec);
}

std::optional<std::string> WsClient::receive(std::chrono::milliseconds timeout) {
  Impl& s = *impl_;
  std::unique_lock<std::mutex> lock(s.mutex);
  if (!s.cv.wait_for(lock, timeout, [&s] { return !s.messages.empty(); })) return std::nullopt;
  std::string m = std::move(s.messages.front());
  s.messages.pop_front();
  return m;
}

std::optional<std::string> WsClient::reply(int id, std::chrono::milliseconds timeout) {
  Impl& s = *impl_;
  const std::string key = "\"id\":" + std::to_string(id);
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock<std::mutex> lock(s.mutex);
  for (;;) {
    for (auto it = s.messages.begin(); it != s.messages.end(); ++it) {
      if (it->find(key) != std::string::npos && it->find("signal.update") == std::string::npos) {
        std::string m = std::move(*it);
        s.messages.erase(it);
        return m;
      }
    }
    if (s.cv.wait_until(lock, deadline) == std::cv_status::timeout) return std::nullopt;
  }
}

std::vector<std::string> WsClient::drain() {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> out(impl_->messages.begin(), impl_->messages.end());
  impl_->messages.clear();
  return out;
}

bool WsClient::closedByServer() const {
  const std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->closed;
}

}  // namespace sot::test
