#pragma once

#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "api.hpp"

// What the method implementations share: the error codes and the typed reading of params.

namespace sot::api {

using Json = nlohmann::json;

/// JSON-RPC 2.0's codes and ours (docs/protocol.md, "Errors").
enum Code : int {
  kParseError = -32700,
  kInvalidRequest = -32600,
  kMethodNotFound = -32601,
  kInvalidParams = -32602,
  kInternalError = -32603,
  kUnauthorized = -32001,
  kNotFound = -32002,
  kAlreadyExists = -32003,
  kTypeMismatch = -32004,
  kCycle = -32005,
  kNotPlugged = -32006,
  kPluginError = -32007,
  kInvalidDeployment = -32008,
  kBusy = -32009,
  kComponentError = -32010,
  kWrongTransport = -32011,
  kRateLimited = -32012,
};

/// A failed call: its code, message and optional data, as the error object says them.
struct RpcError : std::runtime_error {
  RpcError(int c, const std::string& message, Json d = nullptr)
      : std::runtime_error(message), code(c), data(std::move(d)) {}
  int code;
  Json data;
};

/// Compact JSON text; invalid UTF-8 (from a file a message quotes) is replaced, never thrown.
inline std::string toText(const Json& j) {
  return j.dump(-1, ' ', false, Json::error_handler_t::replace);
}

/// The error object of whatever a method threw (RpcError, sot::Error and its codes,
/// DeploymentError with its diagnostics, anything else as an internal error).
Json errorObject(const std::exception_ptr& error);

/// Typed params, each failure an invalid-params error naming the member.
std::string stringParam(const Json& params, const char* name);
const Json& requiredParam(const Json& params, const char* name);
bool boolParam(const Json& params, const char* name, bool fallback);

struct Method {
  std::function<Json(const Json& params, Client& client)> run;
  bool write = false;  ///< needs the token
  /// A write some calls of which only read (command.call of a read-only command): a client
  /// without the token is let through where reads need none, and the method refuses it what
  /// writes.
  bool mayRead = false;
};
using MethodTable = std::map<std::string, Method>;

}  // namespace sot::api
