#include <poll.h>
#include <sys/socket.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read_until.hpp>
#include <boost/asio/write.hpp>
#include <random>

#include "net_clients.hpp"

namespace sot::test {

struct StalledWsClient::Impl {
  boost::asio::io_context io;
  boost::asio::ip::tcp::socket socket{io};
};

StalledWsClient::StalledWsClient(int port) : impl_(std::make_unique<Impl>()) {
  namespace asio = boost::asio;
  auto& sock = impl_->socket;
  sock.open(asio::ip::tcp::v4());
  sock.set_option(asio::socket_base::receive_buffer_size(4096));
  sock.connect({asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  const std::string handshake =
      "GET /api HTTP/1.1\r\nHost: 127.0.0.1:" + std::to_string(port) +
      "\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Version: 13\r\n\r\n";
  asio::write(sock, asio::buffer(handshake));
  std::string response;
  boost::system::error_code ec;
  asio::read_until(sock, asio::dynamic_buffer(response), "\r\n\r\n", ec);
  upgraded_ = response.rfind("HTTP/1.1 101", 0) == 0;
}

StalledWsClient::~StalledWsClient() {
  boost::system::error_code ec;
  impl_->socket.close(ec);
}

void StalledWsClient::send(const std::string& text) {
  std::string frame;
  frame += static_cast<char>(0x81);  // FIN, text
  const std::size_t n = text.size();
  if (n < 126) {
    frame += static_cast<char>(0x80 | n);
  } else {
    frame += static_cast<char>(0x80 | 126);
    frame += static_cast<char>((n >> 8) & 0xff);
    frame += static_cast<char>(n & 0xff);
  }
  std::mt19937 rng(7);
  char mask[4];
  for (char& m : mask) m = static_cast<char>(rng() & 0xff);
  frame.append(mask, 4);
  for (std::size_t i = 0; i < n; ++i) frame += static_cast<char>(text[i] ^ mask[i % 4]);
  boost::system::error_code ec;
  boost::asio::write(impl_->socket, boost::asio::buffer(frame), ec);
}

bool StalledWsClient::closedByServer() {
  // A peer that closed shows as readable with a FIN or an error; data alone does not count.
  pollfd p{impl_->socket.native_handle(), POLLRDHUP, 0};
  return ::poll(&p, 1, 0) > 0 && (p.revents & (POLLRDHUP | POLLHUP | POLLERR)) != 0;
}

}  // namespace sot::test
