#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <cctype>

#include "net_clients.hpp"

namespace sot::test {

HttpResponse rawHttp(int port, const std::string& raw) {
  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::tcp::socket socket(io);
  socket.connect({asio::ip::make_address("127.0.0.1"), static_cast<unsigned short>(port)});
  boost::system::error_code ec;
  // A server that refuses a large body may answer and close before it is all written.
  asio::write(socket, asio::buffer(raw), ec);
  std::string response;
  asio::read(socket, asio::dynamic_buffer(response), ec);
  HttpResponse r;
  const std::size_t end = response.find("\r\n\r\n");
  if (end == std::string::npos) return r;
  const std::string head = response.substr(0, end);
  r.body = response.substr(end + 4);
  std::size_t line = head.find("\r\n");
  const std::string status = head.substr(0, line);
  if (status.size() > 12) r.status = std::stoi(status.substr(9, 3));
  while (line != std::string::npos && line < head.size()) {
    const std::size_t next = head.find("\r\n", line + 2);
    const std::string h =
        head.substr(line + 2, next == std::string::npos ? std::string::npos : next - line - 2);
    const std::size_t colon = h.find(':');
    if (colon != std::string::npos) {
      std::string name = h.substr(0, colon);
      for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      std::string value = h.substr(colon + 1);
      while (!value.empty() && value.front() == ' ') value.erase(value.begin());
      r.headers[name] = value;
    }
    line = next;
  }
  return r;
}

HttpResponse http(int port, const std::string& method, const std::string& path,
                  const std::map<std::string, std::string>& headers, const std::string& body) {
  std::string raw = method + " " + path + " HTTP/1.1\r\n";
  if (headers.count("Host") == 0) raw += "Host: 127.0.0.1:" + std::to_string(port) + "\r\n";
  for (const auto& [k, v] : headers) raw += k + ": " + v + "\r\n";
  if (!body.empty() || method == "POST") {
    raw += "Content-Length: " + std::to_string(body.size()) + "\r\n";
  }
  raw += "Connection: close\r\n\r\n" + body;
  return rawHttp(port, raw);
}

HttpResponse rpc(int port, const std::string& body, const std::string& token) {
  std::map<std::string, std::string> headers{{"Content-Type", "application/json"}};
  if (!token.empty()) headers["Authorization"] = "Bearer " + token;
  return http(port, "POST", "/rpc", headers, body);
}

}  // namespace sot::test
