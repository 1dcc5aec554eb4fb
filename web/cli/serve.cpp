#include "serve.hpp"

#include <api.hpp>
#include <cctype>
#include <cstdio>
#include <http_rules.hpp>
#include <random>
#include <server.hpp>
#include <sot/live_deployment.hpp>
#include <sot/paths.hpp>
#include <sot/runtime.hpp>

namespace sot::cli {

namespace {

/// 128 bits from the system's entropy source, as 32 hex digits.
std::string randomToken() {
  std::random_device device;
  std::string token;
  const char* hex = "0123456789abcdef";
  for (int i = 0; i < 32; ++i) token += hex[device() % 16];
  return token;
}

int portFrom(const Options& o) {
  const std::string text = o.get("port", "8080");
  std::size_t used = 0;
  int port = -1;
  try {
    port = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || port < 0 || port > 65535) {
    throw UsageError("--port expects 0 (any free port) to 65535, got '" + text + "'");
  }
  return port;
}

std::string percentEncode(const std::string& text) {
  std::string out;
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if ((std::isalnum(u) != 0) || c == '-' || c == '.' || c == '_' || c == '~') {
      out += c;
    } else {
      char hex[4];
      std::snprintf(hex, sizeof hex, "%%%02X", u);
      out += hex;
    }
  }
  return out;
}

/// The installed dashboard, in the data folder beside libsot (empty: no page is served).
std::string dashboardDir() {
  const std::string data = dataDir();
  return data.empty() ? data : data + "/dashboard";
}

}  // namespace

struct ApiService::Impl {
  Impl(Runtime& runtime, Session& session, api::ApiOptions api, web::ServerOptions server)
      : live(runtime, session.loader, session.factory),
        dispatcher(runtime, live, session.factory, std::move(api)),
        server(dispatcher, std::move(server)) {}
  LiveDeployment live;
  api::Dispatcher dispatcher;
  web::Server server;
};

ApiService::ApiService(Runtime& runtime, Session& session, const Options& o,
                       const std::string& descriptorDir) {
  api::ApiOptions api;
  api.token = o.has("token") ? o.get("token") : randomToken();
  if (api.token.empty()) throw UsageError("--token must not be empty");
  web::ServerOptions server;
  server.bind = o.get("bind", "127.0.0.1");
  server.port = portFrom(o);
  server.staticDir = o.get("static", dashboardDir());
  api.loopback = web::isLoopbackAddress(server.bind);
  for (const auto& origin : splitCommas(o.get("allow-origin")))
    server.allowedOrigins.push_back(origin);
  api.baseDir = descriptorDir;
  impl_ = std::make_unique<Impl>(runtime, session, std::move(api), std::move(server));
  impl_->server.start();
  if (!o.has("token")) std::printf("token: %s\n", impl_->dispatcher.options().token.c_str());
  std::printf("listening: %s\n", impl_->server.url().c_str());
  // The fragment never reaches the server or its logs; the dashboard reads the token from it.
  std::printf("dashboard: %s#token=%s\n", impl_->server.url().c_str(),
              percentEncode(impl_->dispatcher.options().token).c_str());
  std::fflush(stdout);
}

ApiService::~ApiService() {
  if (impl_) impl_->server.stop();
}

}  // namespace sot::cli
