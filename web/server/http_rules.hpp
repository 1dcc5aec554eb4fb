#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

// The server's checks on what a client sends, kept apart from the transport so that they are
// tested directly: which Host and Origin headers are the server's own, the token of a request,
// which file of the dashboard a path names, and how fast a client may write.

namespace sot::web {

/// The names the server answers to: the bind address and, bound to loopback, "localhost",
/// "127.0.0.1" and "[::1]"; each with the port. Extra names (a reverse proxy's) may be added.
struct Origins {
  std::vector<std::string> hosts;           ///< "host:port"
  std::vector<std::string> allowedOrigins;  ///< besides http://HOST for each host above
  /// Bound to every interface (0.0.0.0, ::): any name with the port. Every call then needs
  /// the token, so a page that rebinds a name to this machine can read nothing.
  std::string anyHostPort;

  static Origins forServer(const std::string& bind, int port, bool loopback,
                           const std::vector<std::string>& extraOrigins);
  /// A Host header (case-insensitive name, port required).
  bool hostAllowed(const std::string& host) const;
  /// An Origin header, given the request's Host; empty (a client that is not a browser) is
  /// allowed.
  bool originAllowed(const std::string& origin, const std::string& host = "") const;
};

/// 127.0.0.0/8 and ::1.
bool isLoopbackAddress(const std::string& address);
/// 0.0.0.0 and ::.
bool isWildcardAddress(const std::string& address);

/// "Authorization: Bearer T" -> T; empty when absent or of another scheme.
std::string bearerToken(const std::string& authorization);
/// The value of `name` in a query string ("a=1&token=T"), percent-decoded.
std::optional<std::string> queryValue(const std::string& query, const std::string& name);
/// Percent-decoding (RFC 3986: '+' stays '+'); nullopt on a malformed escape or an encoded NUL.
std::optional<std::string> percentDecode(const std::string& text);

/// The file a GET path names inside `root`: "/" is index.html; nullopt when the path leaves
/// the root (".." segments, encoded or not), names a hidden file, or holds a backslash or NUL.
std::optional<std::string> staticFilePath(const std::string& root, const std::string& path);
/// The Content-Type of a file by its extension (application/octet-stream when unknown).
const char* contentType(const std::string& file);

/// Writes allowed per client: a token bucket of `burst` writes refilled at `rate` per second.
class WriteBudget {
 public:
  WriteBudget(double rate, double burst) : rate_(rate), burst_(burst), tokens_(burst) {}
  bool take(std::int64_t nowNs);

 private:
  double rate_, burst_, tokens_;
  std::int64_t lastNs_ = 0;
};

/// The write budgets of HTTP clients, one per remote address (a WebSocket client has its own);
/// called from the call thread.
class HttpBudgets {
 public:
  HttpBudgets(double rate, double burst) : rate_(rate), burst_(burst) {}
  bool take(const std::string& remote, std::int64_t nowNs);

 private:
  double rate_, burst_;
  std::mutex mutex_;
  std::map<std::string, WriteBudget> budgets_;
};

}  // namespace sot::web
