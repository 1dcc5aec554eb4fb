// sot call: one JSON-RPC call over HTTP POST /rpc, with Boost.Asio's blocking socket.
#include <boost/asio/connect.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/read.hpp>
#include <boost/asio/write.hpp>
#include <cstdio>
#include <cstdlib>
#include <nlohmann/json.hpp>
#include <string>

#include "options.hpp"

namespace sot::cli {

namespace {

const char* const kCallHelp =
    R"(usage: sot call [--url http://127.0.0.1:8080] [--token T] METHOD ['{json params}']

Makes one JSON-RPC call to a running `sot run` (docs/protocol.md) over HTTP POST /rpc and
prints its result as JSON. The token (printed by `sot run`) is needed for writes, and for every
call when the server is not bound to loopback; $SOT_TOKEN is used when --token is not given,
and $SOT_URL when --url is not.

Exit 0 on success, 1 when the call fails (its error on stderr: code and message), 64 on a wrong
command line.
)";

struct Url {
  std::string host;
  std::string port;
};

Url parseUrl(const std::string& url) {
  const std::string scheme = "http://";
  if (url.rfind(scheme, 0) != 0) throw UsageError("--url must start with http://, got " + url);
  std::string rest = url.substr(scheme.size());
  rest = rest.substr(0, rest.find('/'));
  Url u;
  const std::size_t colon = rest.rfind(':');
  const bool v6 = !rest.empty() && rest.front() == '[';
  if (colon == std::string::npos || (v6 && rest.back() == ']')) {
    u.host = rest;
    u.port = "80";
  } else {
    u.host = rest.substr(0, colon);
    u.port = rest.substr(colon + 1);
  }
  if (v6) u.host = u.host.substr(1, u.host.size() - 2);
  if (u.host.empty()) throw UsageError("--url has no host: " + url);
  return u;
}

/// The response body of one POST, or throws std::runtime_error.
std::string post(const Url& url, const std::string& body, const std::string& token) {
  namespace asio = boost::asio;
  asio::io_context io;
  asio::ip::tcp::resolver resolver(io);
  asio::ip::tcp::socket socket(io);
  asio::connect(socket, resolver.resolve(url.host, url.port));
  const bool v6 = url.host.find(':') != std::string::npos;
  std::string request = "POST /rpc HTTP/1.1\r\nHost: " + (v6 ? "[" + url.host + "]" : url.host) +
                        ":" + url.port +
                        "\r\nContent-Type: application/json\r\nConnection: close\r\n"
                        "Content-Length: " +
                        std::to_string(body.size()) + "\r\n";
  if (!token.empty()) request += "Authorization: Bearer " + token + "\r\n";
  request += "\r\n" + body;
  asio::write(socket, asio::buffer(request));
  std::string response;
  boost::system::error_code ec;
  asio::read(socket, asio::dynamic_buffer(response), ec);
  if (ec && ec != asio::error::eof) throw std::runtime_error(ec.message());
  const std::size_t end = response.find("\r\n\r\n");
  if (end == std::string::npos) throw std::runtime_error("no HTTP response");
  const std::string status = response.substr(0, response.find("\r\n"));
  std::string payload = response.substr(end + 4);
  if (status.find(" 200 ") == std::string::npos) {
    throw std::runtime_error(status.substr(status.find(' ') + 1) + ": " + payload);
  }
  return payload;
}

}  // namespace

int callCommand(const std::vector<std::string>& args) {
  try {
    const Options o = parseOptions(args, {"help"}, {"url", "token"});
    if (o.has("help")) {
      std::fputs(kCallHelp, stdout);
      return kOk;
    }
    if (o.positional.empty() || o.positional.size() > 2) {
      throw UsageError("expected METHOD and optional JSON params (see sot call --help)");
    }
    nlohmann::json params = nlohmann::json::object();
    if (o.positional.size() == 2) {
      params = nlohmann::json::parse(o.positional[1], nullptr, false);
      if (!params.is_object()) throw UsageError("params must be a JSON object: " + o.positional[1]);
    }
    const char* env = std::getenv("SOT_TOKEN");
    const std::string token = o.has("token") ? o.get("token") : (env ? env : "");
    const nlohmann::json request = {
        {"jsonrpc", "2.0"}, {"method", o.positional[0]}, {"params", params}, {"id", 1}};
    const char* envUrl = std::getenv("SOT_URL");
    const Url url = parseUrl(o.get("url", envUrl != nullptr ? envUrl : "http://127.0.0.1:8080"));
    std::string body;
    try {
      body = post(url, request.dump(), token);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "sot call: %s:%s: %s\n", url.host.c_str(), url.port.c_str(), e.what());
      return kFailure;
    }
    const nlohmann::json reply = nlohmann::json::parse(body, nullptr, false);
    if (reply.is_discarded() || !reply.is_object()) {
      std::fprintf(stderr, "sot call: the server's reply is not JSON-RPC: %s\n", body.c_str());
      return kFailure;
    }
    if (reply.contains("error")) {
      const auto& e = reply["error"];
      std::fprintf(stderr, "sot call: error %s: %s\n",
                   e.value("code", nlohmann::json()).dump().c_str(),
                   e.value("message", std::string()).c_str());
      if (e.contains("data")) std::fprintf(stderr, "%s\n", e["data"].dump(2).c_str());
      return kFailure;
    }
    std::printf("%s\n", reply.value("result", nlohmann::json()).dump(2).c_str());
    return flushed("call");
  } catch (const UsageError& e) {
    std::fprintf(stderr, "sot call: %s\n", e.what());
    return kUsage;
  }
}

}  // namespace sot::cli
