#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <sstream>

#include "pendulum_model.hpp"
#include "process.hpp"

namespace sot::test {
namespace {

const std::string kRoot = SOT_TEST_SOURCE_DIR;
const std::string kPendulum = kRoot + "/deploy/pendulum.json";

ProcessResult sot(const std::vector<std::string>& args) { return runProcess(SOT_CLI, args); }

std::vector<nlohmann::json> lines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) out.push_back(nlohmann::json::parse(line));
  return out;
}

TEST(SotCli, BatchPrintsOneLinePerTickMatchingADirectSimulation) {
  const auto r =
      sot({"run", kPendulum, "--ticks", "1000", "--print", "robot.state,controller.force"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const auto ticks = lines(r.out);
  ASSERT_EQ(ticks.size(), 1000u);
  // The gain in deploy/pendulum.json, and the cart-pole's defaults.
  const Eigen::Vector4d k(-5.351681957186544, -69.72168195718655, -8.129459734964323,
                          -19.12945973496432);
  tutorial::State x(0, 0.1, 0, 0);
  for (std::size_t i = 0; i < ticks.size(); ++i) {
    const auto& line = ticks[i];
    ASSERT_EQ(line["tick"], i);
    EXPECT_DOUBLE_EQ(line["time"].get<double>(), 0.001 * static_cast<double>(i));
    const double force = -k.dot(x);
    x = tutorial::pendulumStep(tutorial::PendulumParameters{}, x, force, 0.001);
    const auto state = line["values"]["robot.state"].get<std::vector<double>>();
    for (int j = 0; j < 4; ++j) ASSERT_NEAR(state[j], x(j), 1e-12) << "tick " << i;
    ASSERT_NEAR(line["values"]["controller.force"].get<double>(), force, 1e-9);
  }
  // Key order is part of the format.
  EXPECT_EQ(r.out.rfind("{\"tick\":0,\"time\":0.0,\"values\":{\"robot.state\":", 0), 0u);
}

TEST(SotCli, BatchRunsAreByteIdentical) {
  const std::vector<std::string> args{"run",     kRoot + "/deploy/two_pendulums.json",
                                      "--ticks", "3000",
                                      "--print", "robot.state,heavy.state,heavy_controller.force"};
  const auto a = sot(args);
  const auto b = sot(args);
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_GT(a.out.size(), 100000u);
  EXPECT_TRUE(a.out == b.out);
}

TEST(SotCli, RealTimeRunsForItsDurationAndReportsStatistics) {
  const auto r =
      sot({"run", kPendulum, "--duration", "1.2", "--print", "robot.state", "--port", "0"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_NE(r.out.find("running: pendulum, period 0.001 s"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"robot.state\":"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("ticks: "), std::string::npos);
  EXPECT_NE(r.out.find("p99"), std::string::npos);
}

TEST(SotCli, GraphPrintsDotJsonAndTheDescriptor) {
  const auto dot = sot({"graph", kPendulum});
  ASSERT_EQ(dot.exitCode, 0) << dot.err;
  EXPECT_EQ(dot.out.rfind("digraph", 0), 0u) << dot.out;
  const auto json = sot({"graph", kPendulum, "--format", "json"});
  ASSERT_EQ(json.exitCode, 0);
  const auto g = nlohmann::json::parse(json.out);
  EXPECT_EQ(g["entities"].size(), 2u);
  EXPECT_EQ(g["edges"].size(), 2u);
  const auto desc = sot({"graph", kPendulum, "--format=descriptor"});
  ASSERT_EQ(desc.exitCode, 0);
  EXPECT_EQ(nlohmann::json::parse(desc.out)["name"], "pendulum");
}

TEST(SotCli, TypesAndDescribeDocumentWhatPluginsProvide) {
  const auto types = sot({"types"});
  ASSERT_EQ(types.exitCode, 0) << types.err;
  EXPECT_NE(types.out.find("InvertedPendulum"), std::string::npos) << types.out;
  EXPECT_NE(types.out.find("FeedbackController"), std::string::npos);
  const auto text = sot({"describe", "InvertedPendulum"});
  ASSERT_EQ(text.exitCode, 0) << text.err;
  // Params in declaration order, with their defaults and ranges; then the upstream listings.
  EXPECT_LT(text.out.find("cart_mass"), text.out.find("pendulum_mass"));
  EXPECT_LT(text.out.find("pendulum_mass"), text.out.find("length "));
  EXPECT_NE(text.out.find("> 0"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("signal list"), std::string::npos);
  EXPECT_NE(text.out.find("setCartMass"), std::string::npos);
  const auto json = sot({"describe", "FeedbackController", "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const auto j = nlohmann::json::parse(json.out);
  EXPECT_EQ(j["type"], "FeedbackController");
  EXPECT_EQ(j["plugin"], "tutorial");
  EXPECT_TRUE(j["params"]["properties"].empty());
  EXPECT_EQ(j["signals"].size(), 3u);
  EXPECT_EQ(sot({"describe", "Nope"}).exitCode, 1);
  EXPECT_EQ(sot({"types", "--plugin", "nosuch"}).exitCode, 1);
}

TEST(SotCli, HelpAndUsageErrors) {
  for (const char* cmd : {"run", "check", "graph", "types", "describe", "call"}) {
    const auto h = sot({cmd, "--help"});
    EXPECT_EQ(h.exitCode, 0) << cmd;
    EXPECT_EQ(h.out.rfind(std::string("usage: sot ") + cmd, 0), 0u) << h.out;
  }
  const auto top = sot({"--help"});
  EXPECT_EQ(top.exitCode, 0);
  EXPECT_NE(top.out.find("exit codes"), std::string::npos);
  EXPECT_EQ(sot({}).exitCode, 64);
  EXPECT_EQ(sot({"frobnicate"}).exitCode, 64);
  EXPECT_EQ(sot({"help", "frobnicate"}).exitCode, 64);
  const auto badTicks = sot({"run", kPendulum, "--ticks", "ten"});
  EXPECT_EQ(badTicks.exitCode, 64);
  EXPECT_NE(badTicks.err.find("--ticks expects a non-negative integer, got 'ten'"),
            std::string::npos);
  const auto badSignal = sot({"run", kPendulum, "--ticks", "1", "--print", "robot.stat"});
  EXPECT_EQ(badSignal.exitCode, 64);
  EXPECT_NE(badSignal.err.find("robot"), std::string::npos) << badSignal.err;
  EXPECT_EQ(sot({"graph", kPendulum, "--format", "svg"}).exitCode, 64);
  EXPECT_EQ(sot({"check"}).exitCode, 64);
  EXPECT_EQ(sot({"check", kPendulum, "--frob"}).exitCode, 64);
}

TEST(SotCli, AnInvalidDeploymentExitsTwoWithItsErrors) {
  const auto r = sot({"run", kRoot + "/deploy/missing.json", "--ticks", "1"});
  EXPECT_EQ(r.exitCode, 2);
  EXPECT_NE(r.err.find("missing.json"), std::string::npos) << r.err;
  EXPECT_EQ(sot({"graph", kRoot + "/deploy/missing.json"}).exitCode, 2);
}

}  // namespace
}  // namespace sot::test
