// `sot run` serving the API and `sot call` using it, both run as a user runs them.
#include <gtest/gtest.h>

#include <atomic>
#include <boost/asio/ip/tcp.hpp>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "process.hpp"

namespace sot::test {
namespace {

const std::string kRoot = SOT_TEST_SOURCE_DIR;

ProcessResult sot(const std::vector<std::string>& args) { return runProcess(SOT_CLI, args); }

/// A port free now (the kernel picks it; released at once for the server to take).
int freePort() {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor a(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  return a.local_endpoint().port();
}

/// `sot run` of the pendulum on a free port, in a thread, until --duration ends.
struct Served {
  std::string port;
  std::string url;
  ProcessResult run;
  std::atomic<bool> done{false};
  std::thread thread;
  explicit Served(double seconds) : port(std::to_string(freePort())) {
    url = "http://127.0.0.1:" + port;
    thread = std::thread([this, seconds] {
      run = sot({"run", kRoot + "/deploy/pendulum.json", "--port", port, "--token", "s3cret",
                 "--duration", std::to_string(seconds)});
      done = true;
    });
  }
  ~Served() {
    if (thread.joinable()) thread.join();
  }
  /// Calls runtime.info until it answers, the server ends, or 30 s pass (a loaded machine).
  ProcessResult waitReady() const {
    ProcessResult info;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
    while (!done && std::chrono::steady_clock::now() < deadline) {
      info = sot({"call", "--url", url, "runtime.info"});
      if (info.exitCode == 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    }
    return info;
  }
};

TEST(SotCall, RunServesTheApiAndCallUsesIt) {
  // The port is free when picked but another process may take it before the server binds it:
  // then the server says so and the test picks another.
  std::unique_ptr<Served> served;
  ProcessResult info;
  for (int attempt = 0; attempt < 3; ++attempt) {
    served = std::make_unique<Served>(8.0);
    info = served->waitReady();
    if (info.exitCode == 0) break;
    served->thread.join();
    if (served->run.err.find("cannot listen") == std::string::npos) break;
  }
  ASSERT_EQ(info.exitCode, 0) << info.err << "\nsot run: " << served->run.err;
  const std::string& url = served->url;
  const std::string& port = served->port;
  const ProcessResult& run = served->run;
  EXPECT_EQ(nlohmann::json::parse(info.out)["deployment"], "pendulum");

  const std::string zero = R"({"signal": "controller.gain", "value": [0, 0, 0, 0]})";
  const auto refused = sot({"call", "--url", url, "signal.set", zero});
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_NE(refused.err.find("-32001"), std::string::npos) << refused.err;
  const auto set = sot({"call", "--url", url, "--token", "s3cret", "signal.set", zero});
  EXPECT_EQ(set.exitCode, 0) << set.err;
  EXPECT_TRUE(nlohmann::json::parse(set.out)["tick"].is_number());
  const auto missing = sot({"call", "--url", url, "entity.describe", R"({"name": "ghost"})"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_NE(missing.err.find("ghost"), std::string::npos);
  EXPECT_EQ(sot({"call", "--url", url, "runtime.info", "[1]"}).exitCode, 64);
  setenv("SOT_URL", url.c_str(), 1);
  const auto byEnv = sot({"call", "runtime.info"});
  unsetenv("SOT_URL");
  EXPECT_EQ(byEnv.exitCode, 0) << "the server from SOT_URL: " << byEnv.err;
  EXPECT_EQ(sot({"call", "--url", "ftp://x", "runtime.info"}).exitCode, 64);
  served->thread.join();
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("listening: http://127.0.0.1:" + port + "/"), std::string::npos)
      << run.out;
  EXPECT_EQ(run.out.find("token:"), std::string::npos) << "a given token is not printed";
  // Nothing listens once the run ended.
  EXPECT_EQ(sot({"call", "--url", url, "runtime.info"}).exitCode, 1);
}

TEST(SotCall, AGeneratedTokenIsPrintedAndABusyPortFails) {
  boost::asio::io_context io;
  boost::asio::ip::tcp::acceptor taken(io, {boost::asio::ip::make_address("127.0.0.1"), 0});
  const std::string port = std::to_string(taken.local_endpoint().port());
  const auto busy =
      sot({"run", kRoot + "/deploy/pendulum.json", "--port", port, "--duration", "1"});
  EXPECT_EQ(busy.exitCode, 1);
  EXPECT_NE(busy.err.find("cannot listen on 127.0.0.1:" + port), std::string::npos) << busy.err;
  const auto run =
      sot({"run", kRoot + "/deploy/pendulum.json", "--port", "0", "--duration", "0.5"});
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const std::size_t at = run.out.find("token: ");
  ASSERT_NE(at, std::string::npos) << run.out;
  EXPECT_EQ(run.out.find('\n', at) - at - 7, 32u) << "128 bits in hex";
  EXPECT_EQ(sot({"run", kRoot + "/deploy/pendulum.json", "--ticks", "3", "--port", "1"}).exitCode,
            64);
}

}  // namespace
}  // namespace sot::test
