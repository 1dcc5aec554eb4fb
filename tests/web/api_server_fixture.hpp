#pragma once

#include <gtest/gtest.h>

#include <api.hpp>
#include <memory>
#include <nlohmann/json.hpp>
#include <server.hpp>
#include <sot/deployment.hpp>
#include <sot/live_deployment.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>
#include <string>
#include <thread>

#include "net_clients.hpp"

// A real server on a free loopback port, over the tutorial pendulum running in real time.

namespace sot::test {

using Json = nlohmann::json;

inline const char* const kToken = "test-token-5f2c";

class ApiServer : public ::testing::Test {
 protected:
  void SetUp() override { startWith(web::ServerOptions{}); }
  void TearDown() override { shutDown(); }

  void startWith(web::ServerOptions so, api::ApiOptions ao = {},
                 const std::string& deployment = "/deploy/pendulum.json") {
    const std::string root = SOT_TEST_SOURCE_DIR;
    runtime_ = std::make_unique<Runtime>(loader_.loadFile(root + deployment));
    runtime_->start();
    live_ = std::make_unique<LiveDeployment>(*runtime_, loader_, factory_);
    ao.token = kToken;
    ao.baseDir = root + "/deploy";
    dispatcher_ = std::make_unique<api::Dispatcher>(*runtime_, *live_, factory_, ao);
    so.port = 0;
    so.staticDir = root + "/web/dashboard";
    server_ = std::make_unique<web::Server>(*dispatcher_, so);
    server_->start();
    port_ = server_->port();
  }
  void shutDown() {
    if (server_) server_->stop();
    if (runtime_) runtime_->stop();
    server_.reset();
    dispatcher_.reset();
    live_.reset();
    runtime_.reset();
  }

  /// One call over HTTP; the whole JSON-RPC reply.
  Json call(const std::string& method, const Json& params = Json::object(),
            const std::string& token = kToken) {
    const Json request = {{"jsonrpc", "2.0"}, {"method", method}, {"params", params}, {"id", 7}};
    const HttpResponse r = rpc(port_, request.dump(), token);
    EXPECT_EQ(r.status, 200) << method << ": " << r.body;
    return Json::parse(r.body, nullptr, false);
  }
  Json result(const std::string& method, const Json& params = Json::object()) {
    const Json reply = call(method, params);
    EXPECT_TRUE(reply.contains("result")) << method << ": " << reply.dump();
    return reply.value("result", Json());
  }
  int errorCode(const Json& reply) { return reply["error"].value("code", 0); }

  /// The loop still computes ticks and the server still answers.
  void expectAlive() {
    const std::int64_t before = runtime_->status().tick;
    std::this_thread::sleep_for(std::chrono::milliseconds(30));
    EXPECT_GT(runtime_->status().tick, before) << "the loop stopped ticking";
    EXPECT_FALSE(runtime_->status().faulted) << faultText(runtime_->status().fault);
    EXPECT_EQ(http(port_, "GET", "/health").status, 200) << "the server stopped answering";
  }

  /// The same, without the fixed wait: the tick counter must move within 200 ms.
  void expectStillTicking(const std::string& after) {
    const std::int64_t before = runtime_->status().tick;
    for (int i = 0; i < 40 && runtime_->status().tick == before; ++i) {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    EXPECT_GT(runtime_->status().tick, before) << "the loop stopped after " << after;
    EXPECT_FALSE(runtime_->status().faulted)
        << after << ": " << faultText(runtime_->status().fault);
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_, DeploymentOptions{SOT_TEST_SOURCE_DIR}};
  std::unique_ptr<Runtime> runtime_;
  std::unique_ptr<LiveDeployment> live_;
  std::unique_ptr<api::Dispatcher> dispatcher_;
  std::unique_ptr<web::Server> server_;
  int port_ = 0;
};

}  // namespace sot::test
