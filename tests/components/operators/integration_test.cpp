// Integrator and Derivator in a deployment run in batch by the Runtime, on sines of the tick
// whose sums and differences have closed forms; their order independence; export and reload.
#include <cmath>
#include <sot/deployment.hpp>
#include <sot/runtime.hpp>

#include "operators_test_support.hpp"

namespace sot::test {
namespace {

constexpr double kPeriod = 0.01;
const Vector kOmega = (Vector(3) << 0.05, 0.2, -0.1).finished();
const Vector kPhase = (Vector(3) << 0.3, 0.0, 1.0).finished();
const Vector kInitial = (Vector(3) << 1.0, 2.0, 3.0).finished();

double wave(int i, double k) { return std::sin(kOmega(i) * k + kPhase(i)); }

/// sum over j = 0..k of sin(a j + b), in closed form.
double sineSum(double a, double b, double k) {
  return std::sin((k + 1) * a / 2) * std::sin(b + k * a / 2) / std::sin(a / 2);
}

class IntegrationTest : public ::testing::Test {
 protected:
  IntegrationTest() { addTestPlugins(plugins_); }

  /// w (Wave) -> i (Integrator) -> di (Derivator), and w -> d (Derivator); `derivatorsFirst`
  /// creates the derivators before the integrator, so their tick hooks run first.
  std::unique_ptr<Graph> load(bool derivatorsFirst) {
    const std::string integrator =
        R"({"name": "i", "type": "Integrator", "params": {"initial": [1, 2, 3]}})";
    const std::string derivators =
        R"({"name": "d", "type": "Derivator"}, {"name": "di", "type": "Derivator"})";
    const std::string text = R"({"name": "integration", "period": 0.01,
      "plugins": ["operators", "optest"],
      "entities": [
        {"name": "w", "type": "Wave", "params": {"omega": [0.05, 0.2, -0.1], "phase": [0.3, 0, 1]}},
        )" + (derivatorsFirst ? derivators + ", " + integrator : integrator + ", " + derivators) +
                             R"(],
      "plugs": [{"from": "w.value", "to": "i.sin"}, {"from": "w.value", "to": "d.sin"},
                {"from": "i.sout", "to": "di.sin"}],
      "evaluate": ["d.sout", "di.sout"]})";
    return loader_.loadText(text, "integration.json", "");
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_};
};

TEST_F(IntegrationTest, IntegralsAndDifferencesOfSinesMatchTheirClosedForms) {
  for (bool derivatorsFirst : {false, true}) {
    Runtime rt(load(derivatorsFirst));
    int checked = 0;
    const bool ok = rt.runBatch(400, [&](const Graph& g, std::int64_t tick) {
      const double k = static_cast<double>(tick);
      const Vector s = g.pool.signal("i.sout").peek().asVector();
      const Vector d = g.pool.signal("d.sout").peek().asVector();
      const Vector di = g.pool.signal("di.sout").peek().asVector();
      for (int i = 0; i < 3; ++i) {
        // After tick k's hook: initial + T (w(0) + ... + w(k)).
        EXPECT_NEAR(s(i), kInitial(i) + kPeriod * sineSum(kOmega(i), kPhase(i), k), 1e-12);
        // (w(k) - w(k-1)) / T = 2 cos(omega (k - 1/2) + phase) sin(omega / 2) / T; 0 at k = 0.
        const double diff =
            tick == 0 ? 0.0
                      : 2 * std::cos(kOmega(i) * (k - 0.5) + kPhase(i)) * std::sin(kOmega(i) / 2);
        EXPECT_NEAR(d(i), diff / kPeriod, 1e-10);
        // The derivative of the integral is the input one tick late (sout is a state).
        EXPECT_NEAR(di(i), tick == 0 ? 0.0 : wave(i, k - 1), 1e-10) << derivatorsFirst;
      }
      ++checked;
    });
    EXPECT_TRUE(ok) << faultText(rt.status().fault).c_str();
    EXPECT_EQ(checked, 400);
  }
}

TEST_F(IntegrationTest, TheIntegralConvergesToTheExactOneAsThePeriodShrinks) {
  // The Euler sum against the integral of sin(omega t / T): the error is O(T).
  Runtime rt(load(false));
  ASSERT_TRUE(rt.runBatch(1000));
  const double t = 1000 * kPeriod;  // sout after tick 999 integrates up to t
  const Vector s = rt.execute([](Graph& g) { return g.pool.signal("i.sout").peek().asVector(); });
  for (int i = 0; i < 3; ++i) {
    const double w = kOmega(i) / kPeriod;  // rad per second
    const double exact = kInitial(i) + (std::cos(kPhase(i)) - std::cos(w * t + kPhase(i))) / w;
    EXPECT_NEAR(s(i), exact, 2 * kPeriod) << i;
  }
}

TEST_F(IntegrationTest, ExportResumesTheIntegralAndResetSetsIt) {
  auto g = load(false);
  Runtime rt(std::move(g));
  ASSERT_TRUE(rt.runBatch(50));
  const auto [text, state] = rt.execute([&](Graph& graph) {
    return std::make_pair(exportDescriptor(graph, factory_),
                          graph.pool.signal("i.sout").peek().asVector());
  });
  auto again = loader_.loadText(text, "export.json", "");
  EXPECT_EQ(again->pool.signal("i.sout").peek().asVector(), state);
  Entity& i = again->pool.entity("i");
  i.call("reset", {Value(Vector(Vector::Zero(3)))});
  ASSERT_TRUE(again->scheduler.tick(0, kPeriod)) << again->scheduler.fault();
  const Vector s = again->pool.signal("i.sout").peek().asVector();
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(s(k), kPeriod * wave(k, 0), 1e-15);
}

TEST_F(IntegrationTest, ASizeChangeFaultsNamingTheSignal) {
  Pool pool;
  Entity& i = pool.create(operatorsFactory(), "Integrator", "i");
  Entity& d = pool.create(operatorsFactory(), "Derivator", "d");
  i.applyParams(withDefaults("Integrator", [] {
    Params p;
    p.set("initial", kInitial);
    return p;
  }()));
  i.signal("sin").setValue(Value(Vector(Vector::Ones(2))));
  d.signal("sin").setValue(Value(Vector(Vector::Ones(2))));
  Scheduler scheduler(pool);
  scheduler.compile();
  EXPECT_FALSE(scheduler.tick(0, kPeriod));
  EXPECT_EQ(std::string(scheduler.fault()), "signal i.sin: size 2, expected 3 (the size of sout)");
  pool.remove("i");
  scheduler.compile();
  scheduler.clearFault();
  ASSERT_TRUE(scheduler.tick(1, kPeriod)) << scheduler.fault();
  d.signal("sin").setValue(Value(Vector(Vector::Ones(4))));
  scheduler.addSignal("d.sout");
  scheduler.compile();
  EXPECT_FALSE(scheduler.tick(2, kPeriod));
  EXPECT_EQ(std::string(scheduler.fault()),
            "signal d.sin: size 4, expected 2 (its size at the previous tick)");
}

}  // namespace
}  // namespace sot::test
