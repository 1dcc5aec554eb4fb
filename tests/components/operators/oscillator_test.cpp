// Oscillator run in batch by the Runtime: its values against the closed form at t = tick *
// period, and its derivative against central differences of the closed form.
#include <cmath>
#include <sot/deployment.hpp>
#include <sot/runtime.hpp>

#include "operators_test_support.hpp"

namespace sot::test {
namespace {

constexpr double kPeriod = 0.004;
constexpr double kOmega = 2.5;
const Eigen::Vector3d kAmplitude(0.1, 0.2, 0.0);
const Eigen::Vector3d kPhase(0.0, 1.5707963267948966, 0.3);
const Eigen::Vector3d kOffset(0.4, -0.2, 1.0);

double closedForm(int i, double t) {
  return kOffset(i) + kAmplitude(i) * std::sin(kOmega * t + kPhase(i));
}

TEST(Oscillator, FollowsItsClosedFormAndItsDerivative) {
  Factory factory;
  PluginLoader plugins(factory);
  addTestPlugins(plugins);
  DeploymentLoader loader(factory, plugins);
  const std::string text = R"({"name": "osc", "period": 0.004, "plugins": ["operators"],
    "entities": [{"name": "o", "type": "Oscillator", "params": {"amplitude": [0.1, 0.2, 0.0],
      "omega": 2.5, "phase": [0.0, 1.5707963267948966, 0.3], "offset": [0.4, -0.2, 1.0]}}],
    "evaluate": ["o.sout"]})";
  Runtime rt(loader.loadText(text, "osc.json", ""));
  int checked = 0;
  const bool ok = rt.runBatch(300, [&](const Graph& g, std::int64_t tick) {
    // After tick k the tick hook has written the values the graph reads at tick k + 1.
    const double t = static_cast<double>(tick + 1) * kPeriod;
    const Vector s = g.pool.signal("o.sout").peek().asVector();
    const Vector d = g.pool.signal("o.soutdot").peek().asVector();
    for (int i = 0; i < 3; ++i) {
      constexpr double h = 1e-6;
      EXPECT_NEAR(s(i), closedForm(i, t), 1e-12) << "tick " << tick;
      EXPECT_NEAR(d(i), (closedForm(i, t + h) - closedForm(i, t - h)) / (2 * h), 1e-8);
    }
    ++checked;
  });
  EXPECT_TRUE(ok);
  EXPECT_EQ(checked, 300);
}

TEST(Oscillator, RefusesAPhaseOfAnotherSize) {
  Factory factory;
  PluginLoader plugins(factory);
  addTestPlugins(plugins);
  DeploymentLoader loader(factory, plugins);
  const std::string text = R"({"name": "osc", "plugins": ["operators"],
    "entities": [{"name": "o", "type": "Oscillator", "params": {"amplitude": [1, 2], "phase": [0]}}]})";
  try {
    loader.loadText(text, "osc.json", "");
    ADD_FAILURE() << "loaded";
  } catch (const DeploymentError& e) {
    EXPECT_NE(std::string(e.what()).find("param phase has size 1, expected that of amplitude, 2"),
              std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace sot::test
