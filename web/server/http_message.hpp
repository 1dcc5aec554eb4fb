#pragma once

#include <string>
#include <utility>
#include <vector>

// An HTTP request and response as the server's rules see them, free of the transport: the
// websocketpp unit copies the headers it needs in and writes the response out.

namespace sot::web {

struct HttpRequest {
  std::string method;
  std::string resource;  ///< the path and the query, as sent
  std::string host;
  std::string origin;
  std::string contentType;
  std::string authorization;
  std::string ifNoneMatch;
};

struct HttpResponse {
  int status = 200;
  std::vector<std::pair<std::string, std::string>> headers;
  /// Content-Length follows it; a HEAD response has none and names the length in `headers`.
  std::string body;
  bool refused = false;  ///< counted in ServerStats::refused

  void header(std::string name, std::string value) {
    headers.emplace_back(std::move(name), std::move(value));
  }
  /// The value of header `name` (exact case), empty when absent.
  std::string headerValue(const std::string& name) const {
    for (const auto& [n, v] : headers) {
      if (n == name) return v;
    }
    return {};
  }
};

}  // namespace sot::web
