// The default whole-body deployment (deploy/humanoid.json) on the adult humanoid, run in batch
// with the real plugins: the seed's promises measured over 10 s of robot time.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <sot/deployment.hpp>
#include <sot/plugin_loader.hpp>
#include <sot/runtime.hpp>
#include <vector>

#include "../rt/alloc_counter.hpp"

namespace sot::test {
namespace {

class HumanoidDeployment : public ::testing::Test {
 protected:
  std::unique_ptr<Graph> load() {
    return loader_.loadFile(std::string(SOT_TEST_SOURCE_DIR) + "/deploy/humanoid.json");
  }
  /// A task's error norm at `tick`: computed on demand, since the solver reads only `task`.
  static double norm(const Graph& g, const char* signal, std::int64_t tick) {
    return g.pool.signal(signal).read(tick).asDouble();
  }

  Factory factory_;
  PluginLoader plugins_{factory_};
  DeploymentLoader loader_{factory_, plugins_, DeploymentOptions{SOT_TEST_SOURCE_DIR}};
};

TEST_F(HumanoidDeployment, FeetStayCoMHoldsHandTracksAndLimitsHoldFor10s) {
  auto graph = load();
  const std::int64_t ticks = std::llround(10.0 / graph->period);
  const Vector lower = graph->pool.signal("dynamic.lowerJl").peek().asVector();
  const Vector upper = graph->pool.signal("dynamic.upperJl").peek().asVector();
  Runtime rt(std::move(graph));
  double worstFoot = 0, worstCom = 0, worstLimit = 0, lateHand = 0;
  const bool ok = rt.runBatch(ticks, [&](const Graph& g, std::int64_t tick) {
    worstFoot = std::max(
        {worstFoot, norm(g, "left_foot.errorNorm", tick), norm(g, "right_foot.errorNorm", tick)});
    worstCom = std::max(worstCom, norm(g, "com.errorNorm", tick));
    if (tick * g.period > 3.0) lateHand = std::max(lateHand, norm(g, "right_hand.errorNorm", tick));
    const Vector q = g.pool.signal("device.state").peek().asVector();
    ASSERT_TRUE(q.allFinite()) << "tick " << tick;
    for (Eigen::Index i = 6; i < q.size(); ++i) {
      worstLimit = std::max({worstLimit, lower(i) - q(i), q(i) - upper(i)});
    }
  });
  ASSERT_TRUE(ok) << faultText(rt.status().fault).c_str();
  // The solver keeps J qdot exactly; what moves a foot is the device's Euler step (second order
  // in dt), which the feet tasks' gain corrects at once: micrometres.
  EXPECT_LT(worstFoot, 1e-5) << "the feet must not move";
  EXPECT_LT(worstCom, 1e-4) << "the CoM stays above the feet";
  EXPECT_LT(lateHand, 5e-3) << "the hand follows the moving target once it has reached it";
  EXPECT_LE(worstLimit, 1e-9) << "no joint leaves its limits";
}

TEST_F(HumanoidDeployment, TheSmallHumanoidsHandErrorDecaysAtItsGain) {
  // A feasible level under feet and CoM: e(k) = (1 - gain dt)^k e(0), the discrete
  // exp(-gain t), as long as the integration's second-order term stays small.
  Runtime rt(loader_.loadFile(std::string(SOT_TEST_SOURCE_DIR) + "/deploy/small_humanoid.json"));
  double e0 = 0, dt = 0;
  std::vector<double> ratio;
  ASSERT_TRUE(rt.runBatch(300, [&](const Graph& g, std::int64_t tick) {
    const double e = norm(g, "right_hand.errorNorm", tick);
    if (tick == 0) {
      e0 = e;
      dt = g.period;
    }
    if (tick > 0 && tick % 50 == 0) ratio.push_back(e / e0);
  }));
  const double gain = 3.0;
  for (std::size_t i = 0; i < ratio.size(); ++i) {
    const double k = 50.0 * static_cast<double>(i + 1);
    EXPECT_NEAR(ratio[i] / std::pow(1.0 - gain * dt, k), 1.0, 0.02) << "tick " << k;
  }
}

TEST_F(HumanoidDeployment, TheArmDrawsItsCircleWithinItsLimits) {
  auto graph = loader_.loadFile(std::string(SOT_TEST_SOURCE_DIR) + "/deploy/arm.json");
  const Vector lower = graph->pool.signal("dynamic.lowerJl").peek().asVector();
  const Vector upper = graph->pool.signal("dynamic.upperJl").peek().asVector();
  Runtime rt(std::move(graph));
  double late = 0, worstLimit = 0;
  ASSERT_TRUE(rt.runBatch(10000, [&](const Graph& g, std::int64_t tick) {
    if (tick > 1000) late = std::max(late, norm(g, "tool.errorNorm", tick));
    const Vector q = g.pool.signal("device.state").peek().asVector();
    worstLimit = std::max({worstLimit, (lower - q).maxCoeff(), (q - upper).maxCoeff()});
  }));
  // A 5 cm/s target followed by a gain of 10 without feed-forward lags by v / gain = 5 mm.
  EXPECT_LT(late, 5.5e-3);
  EXPECT_LE(worstLimit, 1e-9);
}

/// Runs `g` for 10 s and returns the largest joint-limit and velocity-limit violations and
/// whether every control stayed finite.
struct Safety {
  double position = 0, velocity = 0;
  bool finite = true;
};
Safety runTenSeconds(std::unique_ptr<Graph> graph,
                     const std::function<void(const Graph&, std::int64_t)>& also) {
  const Vector lower = graph->pool.signal("dynamic.lowerJl").peek().asVector();
  const Vector upper = graph->pool.signal("dynamic.upperJl").peek().asVector();
  const Vector speed = graph->pool.signal("dynamic.upperVl").peek().asVector();
  const std::int64_t ticks = std::llround(10.0 / graph->period);
  Runtime rt(std::move(graph));
  Safety s;
  const bool ok = rt.runBatch(ticks, [&](const Graph& g, std::int64_t tick) {
    const Vector q = g.pool.signal("device.state").peek().asVector();
    const Vector u = g.pool.signal("sot.control").peek().asVector();
    s.finite = s.finite && q.allFinite() && u.allFinite();
    const Eigen::Index first = q.size() - lower.size() + (lower(0) < -1e300 ? 6 : 0);
    for (Eigen::Index i = first; i < q.size(); ++i) {
      s.position = std::max({s.position, lower(i) - q(i), q(i) - upper(i)});
      s.velocity = std::max(s.velocity, std::abs(u(i)) - speed(i));
    }
    also(g, tick);
  });
  EXPECT_TRUE(ok) << faultText(rt.status().fault).c_str();
  return s;
}

TEST_F(HumanoidDeployment, AnUnreachableTargetKeepsFeetCoMAndLimits) {
  auto g = load();
  Homogeneous far = Homogeneous::Identity();
  far.topRightCorner<3, 1>() << 2.0, -1.0, 0.3;  // far beyond the arm's reach
  g->pool.signal("right_hand_feature.reference").setValue(Value(far));
  double foot = 0, com = 0, lateFoot = 0, lateCom = 0;
  const Safety s = runTenSeconds(std::move(g), [&](const Graph& gr, std::int64_t tick) {
    const double f =
        std::max(norm(gr, "left_foot.errorNorm", tick), norm(gr, "right_foot.errorNorm", tick));
    const double c = norm(gr, "com.errorNorm", tick);
    foot = std::max(foot, f);
    com = std::max(com, c);
    if (static_cast<double>(tick) * gr.period > 8.0) {
      lateFoot = std::max(lateFoot, f);
      lateCom = std::max(lateCom, c);
    }
  });
  EXPECT_TRUE(s.finite);
  // While the body swings at its velocity limits, the device's Euler step (second order in
  // dt |v|^2) lets the feet and the CoM drift by millimetres; their tasks pull them back once
  // the arm has stretched out. The hand keeps pulling, and the joints it saturates alternate
  // between their two velocity limits from tick to tick (docs/components/solver.md, "Known
  // limits"): the feet stay within tenths of a millimetre.
  EXPECT_LT(foot, 1e-2);
  EXPECT_LT(com, 2e-3);
  EXPECT_LT(lateFoot, 1e-3);
  EXPECT_LT(lateCom, 5e-4);
  EXPECT_LE(s.position, 1e-9);
  EXPECT_LE(s.velocity, 1e-9);
}

TEST_F(HumanoidDeployment, TheArmAtFullStretchStaysBoundedAndFinite) {
  auto g = loader_.loadFile(std::string(SOT_TEST_SOURCE_DIR) + "/deploy/arm.json");
  Homogeneous far = Homogeneous::Identity();
  far.topRightCorner<3, 1>() << 0.0, 0.0, 3.0;  // straight up, out of reach: the arm stretches
  g->pool.signal("tool_feature.reference").setValue(Value(far));
  g->pool.signal("tool_feature.selec").setValue(Value(std::string("111000")));
  const Safety s = runTenSeconds(std::move(g), [](const Graph&, std::int64_t) {});
  EXPECT_TRUE(s.finite);
  EXPECT_LE(s.position, 1e-9);
  EXPECT_LE(s.velocity, 1e-9);
}

TEST_F(HumanoidDeployment, ATickAllocatesNothingAfterWarmUp) {
  Runtime rt(load());
  ASSERT_TRUE(rt.runBatch(20));
  AllocWindow window;
  ASSERT_TRUE(rt.runBatch(200));
  EXPECT_EQ(window.delta().total(), 0u);
}

}  // namespace
}  // namespace sot::test
