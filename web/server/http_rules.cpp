#include "http_rules.hpp"

#include <algorithm>
#include <cctype>

namespace sot::web {

namespace {

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

int hexValue(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

}  // namespace

bool isLoopbackAddress(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1";
}

bool isWildcardAddress(const std::string& address) {
  return address == "0.0.0.0" || address == "::";
}

Origins Origins::forServer(const std::string& bind, int port, bool loopback,
                           const std::vector<std::string>& extraOrigins) {
  Origins o;
  const std::string p = ":" + std::to_string(port);
  const bool v6 = bind.find(':') != std::string::npos;
  o.hosts.push_back(lower(v6 ? "[" + bind + "]" : bind) + p);
  if (isWildcardAddress(bind)) o.anyHostPort = p;
  if (loopback || isLoopbackAddress(bind)) {
    for (const char* name : {"127.0.0.1", "localhost", "[::1]"}) o.hosts.push_back(name + p);
  }
  for (const auto& origin : extraOrigins) o.allowedOrigins.push_back(lower(origin));
  return o;
}

bool Origins::hostAllowed(const std::string& host) const {
  const std::string h = lower(host);
  if (!anyHostPort.empty() && h.size() > anyHostPort.size() &&
      h.compare(h.size() - anyHostPort.size(), anyHostPort.size(), anyHostPort) == 0) {
    return true;
  }
  return std::find(hosts.begin(), hosts.end(), h) != hosts.end();
}

bool Origins::originAllowed(const std::string& origin, const std::string& host) const {
  if (origin.empty()) return true;
  const std::string o = lower(origin);
  for (const auto& h : hosts) {
    if (o == "http://" + h) return true;
  }
  // Bound to every interface: the page's own origin is the name it reached the server by.
  if (!anyHostPort.empty() && hostAllowed(host) && o == "http://" + lower(host)) return true;
  return std::find(allowedOrigins.begin(), allowedOrigins.end(), o) != allowedOrigins.end();
}

std::string bearerToken(const std::string& authorization) {
  const std::string scheme = "bearer ";
  if (authorization.size() <= scheme.size() ||
      lower(authorization.substr(0, scheme.size())) != scheme) {
    return {};
  }
  std::string token = authorization.substr(scheme.size());
  while (!token.empty() && token.front() == ' ') token.erase(token.begin());
  while (!token.empty() && token.back() == ' ') token.pop_back();
  return token;
}

std::optional<std::string> percentDecode(const std::string& text) {
  std::string out;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] != '%') {
      out += text[i];
      continue;
    }
    const int hi = i + 1 < text.size() ? hexValue(text[i + 1]) : -1;
    const int lo = i + 2 < text.size() ? hexValue(text[i + 2]) : -1;
    if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) return std::nullopt;
    out += static_cast<char>(hi * 16 + lo);
    i += 2;
  }
  return out;
}

std::optional<std::string> queryValue(const std::string& query, const std::string& name) {
  std::size_t start = 0;
  while (start <= query.size()) {
    const std::size_t end = std::min(query.find('&', start), query.size());
    const std::string pair = query.substr(start, end - start);
    const std::size_t eq = pair.find('=');
    if (pair.substr(0, eq) == name) {
      return eq == std::string::npos ? std::optional<std::string>("")
                                     : percentDecode(pair.substr(eq + 1));
    }
    start = end + 1;
  }
  return std::nullopt;
}

std::optional<std::string> staticFilePath(const std::string& root, const std::string& path) {
  const std::string resource = path.substr(0, path.find_first_of("?#"));
  const auto decoded = percentDecode(resource);
  if (!decoded || decoded->empty() || decoded->front() != '/') return std::nullopt;
  if (decoded->find('\\') != std::string::npos) return std::nullopt;
  std::string rel = decoded->substr(1);
  if (rel.empty() || rel.back() == '/') rel += "index.html";
  std::size_t start = 0;
  while (start < rel.size()) {
    const std::size_t end = std::min(rel.find('/', start), rel.size());
    const std::string segment = rel.substr(start, end - start);
    // Empty, hidden (".", "..", ".git") segments never name a dashboard file.
    if (segment.empty() || segment.front() == '.') return std::nullopt;
    start = end + 1;
  }
  return root + "/" + rel;
}

const char* contentType(const std::string& file) {
  const std::size_t dot = file.rfind('.');
  const std::string ext = dot == std::string::npos ? "" : lower(file.substr(dot + 1));
  if (ext == "html" || ext == "htm") return "text/html; charset=utf-8";
  if (ext == "js" || ext == "mjs") return "text/javascript; charset=utf-8";
  if (ext == "css") return "text/css; charset=utf-8";
  if (ext == "json" || ext == "map") return "application/json";
  if (ext == "svg") return "image/svg+xml";
  if (ext == "png") return "image/png";
  if (ext == "ico") return "image/x-icon";
  if (ext == "txt") return "text/plain; charset=utf-8";
  if (ext == "wasm") return "application/wasm";
  if (ext == "urdf" || ext == "xml") return "application/xml";
  if (ext == "stl") return "model/stl";
  return "application/octet-stream";
}

bool WriteBudget::take(std::int64_t nowNs) {
  if (lastNs_ != 0) {
    tokens_ = std::min(burst_, tokens_ + rate_ * static_cast<double>(nowNs - lastNs_) * 1e-9);
  }
  lastNs_ = nowNs;
  if (tokens_ < 1.0) return false;
  tokens_ -= 1.0;
  return true;
}

bool HttpBudgets::take(const std::string& remote, std::int64_t nowNs) {
  const std::lock_guard<std::mutex> lock(mutex_);
  if (budgets_.size() > 4096) budgets_.clear();  // bounded: forgetting resets to a full burst
  return budgets_.try_emplace(remote, rate_, burst_).first->second.take(nowNs);
}

}  // namespace sot::web
