// JSON-RPC 2.0 framing: parsing, requests and notifications, batches, authorisation, errors.
#include <sot/deployment.hpp>
#include <sot/error.hpp>

#include "methods.hpp"
#include "rpc.hpp"

namespace sot::api {

namespace {

int codeOf(ErrorCode code) {
  switch (code) {
    case ErrorCode::InvalidArgument:
      return kInvalidParams;
    case ErrorCode::NotFound:
      return kNotFound;
    case ErrorCode::AlreadyExists:
      return kAlreadyExists;
    case ErrorCode::TypeMismatch:
      return kTypeMismatch;
    case ErrorCode::Cycle:
      return kCycle;
    case ErrorCode::NotPlugged:
      return kNotPlugged;
    case ErrorCode::PluginError:
      return kPluginError;
    case ErrorCode::InvalidDeployment:
      return kInvalidDeployment;
    case ErrorCode::Busy:
      return kBusy;
    case ErrorCode::Internal:
      return kComponentError;
  }
  return kInternalError;
}

Json diagnosticsJson(const std::vector<Diagnostic>& diagnostics) {
  Json list = Json::array();
  for (const Diagnostic& d : diagnostics) {
    list.push_back({{"file", d.file},
                    {"line", d.line},
                    {"column", d.column},
                    {"pointer", d.pointer},
                    {"message", d.message},
                    {"text", d.text()}});
  }
  return {{"diagnostics", list}};
}

Json reply(const Json& id, const char* key, Json value) {
  return {{"jsonrpc", "2.0"}, {key, std::move(value)}, {"id", id}};
}

/// Requests in one batch: a bound on the work and the reply one message can ask for.
constexpr std::size_t kMaxBatch = 256;

bool validId(const Json& id) { return id.is_string() || id.is_number_integer() || id.is_null(); }

}  // namespace

Json errorObject(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const RpcError& e) {
    Json o = {{"code", e.code}, {"message", e.what()}};
    if (!e.data.is_null()) o["data"] = e.data;
    return o;
  } catch (const DeploymentError& e) {
    return {{"code", kInvalidDeployment},
            {"message", e.what()},
            {"data", diagnosticsJson(e.diagnostics())}};
  } catch (const Error& e) {
    return {{"code", codeOf(e.code())},
            {"message", e.what()},
            {"data", {{"kind", errorCodeName(e.code())}}}};
  } catch (const Json::parse_error& e) {
    // Clients' text is parsed before any method runs: this is the server's own data.
    return {{"code", kInternalError}, {"message", std::string("internal error: ") + e.what()}};
  } catch (const Json::exception& e) {
    return {{"code", kInvalidParams}, {"message", e.what()}};
  } catch (const std::exception& e) {
    return {{"code", kInternalError}, {"message", std::string("internal error: ") + e.what()}};
  } catch (...) {
    return {{"code", kInternalError}, {"message", "internal error"}};
  }
}

std::string stringParam(const Json& params, const char* name) {
  const Json& v = requiredParam(params, name);
  if (!v.is_string()) {
    throw RpcError(kInvalidParams, std::string("params.") + name + " must be a string");
  }
  return v.get<std::string>();
}

const Json& requiredParam(const Json& params, const char* name) {
  if (!params.contains(name)) {
    throw RpcError(kInvalidParams, std::string("params.") + name + " is missing");
  }
  return params[name];
}

bool boolParam(const Json& params, const char* name, bool fallback) {
  if (!params.contains(name)) return fallback;
  if (!params[name].is_boolean()) {
    throw RpcError(kInvalidParams, std::string("params.") + name + " must be true or false");
  }
  return params[name].get<bool>();
}

int jsonDepth(const std::string& text, int limit) {
  int depth = 0, deepest = 0;
  bool inString = false, escaped = false;
  for (const char c : text) {
    if (inString) {
      if (escaped) {
        escaped = false;
      } else if (c == '\\') {
        escaped = true;
      } else if (c == '"') {
        inString = false;
      }
      continue;
    }
    if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
      if (deepest > limit) return deepest;
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
  return deepest;
}

struct Dispatcher::Methods {
  MethodTable table;
};

Dispatcher::Dispatcher(Runtime& runtime, LiveDeployment& live, const Factory& factory,
                       ApiOptions options)
    : runtime_(runtime),
      options_(std::move(options)),
      watches_(runtime),
      methods_(std::make_unique<Methods>()) {
  methods_->table = makeMethods(runtime_, live, factory, options_, *this, graphVersion_);
}

Dispatcher::~Dispatcher() = default;

std::unique_ptr<Subscriptions> Dispatcher::newSubscriptions() {
  return std::make_unique<Subscriptions>(runtime_, options_, watches_, graphVersion_);
}

bool Dispatcher::tokenMatches(const std::string& token) const {
  const std::string& want = options_.token;
  if (want.empty()) return false;
  unsigned char diff = token.size() == want.size() ? 0 : 1;
  for (std::size_t i = 0; i < token.size(); ++i) {
    diff |= static_cast<unsigned char>(token[i] ^ want[i % want.size()]);
  }
  return diff == 0;
}

namespace {

/// One request object of a message; null when it is a notification (no reply).
Json callOne(const Json& request, Client& client, const MethodTable& table,
             const ApiOptions& options) {
  if (!request.is_object() || request.value("jsonrpc", Json()) != "2.0" ||
      !request.contains("method") || !request["method"].is_string() ||
      (request.contains("id") && !validId(request["id"])) ||
      (request.contains("params") && !request["params"].is_object() &&
       !request["params"].is_array())) {
    const Json id = request.is_object() && request.contains("id") && validId(request["id"])
                        ? request["id"]
                        : Json();
    return reply(id, "error",
                 {{"code", kInvalidRequest},
                  {"message",
                   "not a JSON-RPC 2.0 request: expected {\"jsonrpc\": \"2.0\", \"method\": "
                   "string, \"params\"?: object, \"id\"?: string or integer}"}});
  }
  const bool notification = !request.contains("id");
  const Json id = notification ? Json() : request["id"];
  const std::string name = request["method"].get<std::string>();
  Json result;
  try {
    const auto it = table.find(name);
    if (it == table.end()) throw RpcError(kMethodNotFound, "unknown method \"" + name + "\"");
    const Method& m = it->second;
    const bool write = m.write && !(m.mayRead && options.loopback);
    if ((write || !options.loopback) && !client.authenticated && name != "auth") {
      throw RpcError(kUnauthorized, "method " + name + " needs the token" +
                                        (write ? "" : " (the server is not bound to loopback)"));
    }
    // A client without the token here only reads (the method refuses it the rest): no budget.
    if (m.write && client.authenticated && client.writeAllowed && !client.writeAllowed()) {
      throw RpcError(kRateLimited, "too many writes: at most " +
                                       std::to_string(static_cast<int>(options.writesPerSecond)) +
                                       " per second, in bursts of " +
                                       std::to_string(static_cast<int>(options.writeBurst)));
    }
    const Json params = request.value("params", Json::object());
    if (params.is_array() && !params.empty()) {
      throw RpcError(kInvalidParams, "params must be an object of named members");
    }
    result = m.run(params.is_array() ? Json::object() : params, client);
  } catch (...) {
    if (notification) return nullptr;
    return reply(id, "error", errorObject(std::current_exception()));
  }
  if (notification) return nullptr;
  return reply(id, "result", std::move(result));
}

}  // namespace

std::string Dispatcher::handle(const std::string& text, Client& client) {
  try {
    if (jsonDepth(text, options_.maxDepth) > options_.maxDepth) {
      return toText(
          reply(nullptr, "error",
                {{"code", kInvalidRequest},
                 {"message", "JSON nested deeper than " + std::to_string(options_.maxDepth)}}));
    }
    const Json message = Json::parse(text, nullptr, false);
    if (message.is_discarded()) {
      return toText(reply(nullptr, "error", {{"code", kParseError}, {"message", "not JSON"}}));
    }
    if (!message.is_array()) {
      const Json r = callOne(message, client, methods_->table, options_);
      return r.is_null() ? std::string() : toText(r);
    }
    if (message.size() > kMaxBatch) {
      return toText(reply(nullptr, "error",
                          {{"code", kInvalidRequest},
                           {"message", "a batch of " + std::to_string(message.size()) +
                                           " requests: at most " + std::to_string(kMaxBatch)}}));
    }
    if (message.empty()) {
      return toText(
          reply(nullptr, "error", {{"code", kInvalidRequest}, {"message", "empty batch"}}));
    }
    Json replies = Json::array();
    for (const Json& request : message) {
      Json r = callOne(request, client, methods_->table, options_);
      if (!r.is_null()) replies.push_back(std::move(r));
    }
    return replies.empty() ? std::string() : toText(replies);
  } catch (...) {
    return toText(reply(nullptr, "error", errorObject(std::current_exception())));
  }
}

}  // namespace sot::api
