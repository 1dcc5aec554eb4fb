// GainAdaptive: the closed form a exp(-b |e|) + c and its limits, computed here from g0, ginf
// and slope; the degenerate a = 0; the refusals; params round trip.
#include <cmath>

#include "tasks_fixture.hpp"

namespace sot::test {
namespace {

class GainAdaptiveTest : public TasksTest {
 protected:
  /// The gain for an error of norm `norm` (along a random direction of size 4).
  double gainAt(double norm) {
    Vector e = randomVector(rng_, 4);
    e *= norm / e.norm();
    pool_.signal("G.error").setValue(Value(e));
    return num("G.gain", t_++);
  }

  Entity& gain(double g0, double ginf, double slope) {
    Entity& g = create("GainAdaptive", "G");
    g.call("set", {Value(g0), Value(ginf), Value(slope)});
    return g;
  }

  Time t_ = 0;
};

TEST_F(GainAdaptiveTest, FollowsTheClosedForm) {
  const double g0 = 5.0, ginf = 0.5, slope = 12.0;
  gain(g0, ginf, slope);
  const double a = g0 - ginf, b = slope / a, c = ginf;
  std::uniform_real_distribution<double> norms(0.0, 3.0);
  for (int i = 0; i < 20; ++i) {
    const double n = norms(rng_);
    EXPECT_NEAR(gainAt(n), a * std::exp(-b * n) + c, 1e-14) << n;
  }
}

TEST_F(GainAdaptiveTest, IsG0AtZeroGinfAtInfinityAndMinusSlopeIsItsDerivativeAtZero) {
  const double g0 = 2.0, ginf = 0.2, slope = 3.0;
  gain(g0, ginf, slope);
  EXPECT_EQ(gainAt(0.0), g0);
  EXPECT_NEAR(gainAt(1e3), ginf, 1e-15);
  // A one-sided second-order difference at 0: (-3 f(0) + 4 f(h) - f(2h)) / 2h, error O(h^2).
  const double h = 1e-4;
  const double derivative = (-3.0 * gainAt(0.0) + 4.0 * gainAt(h) - gainAt(2 * h)) / (2 * h);
  EXPECT_NEAR(-derivative, slope, 1e-6);
}

TEST_F(GainAdaptiveTest, EqualEndsGiveAConstantGain) {
  gain(0.7, 0.7, 5.0);  // a = 0: upstream sets b = 0, slope is ignored
  for (double n : {0.0, 0.3, 10.0, 1e9}) EXPECT_EQ(gainAt(n), 0.7) << n;
  pool_.entity("G").call("setConstant", {Value(1.5)});
  EXPECT_EQ(gainAt(2.0), 1.5);
  // Upstream's defaults are such a constant: 0.1.
  create("GainAdaptive", "H").signal("error").setValue(Value(Vector(Vector::Ones(2))));
  EXPECT_EQ(num("H.gain", 0), 0.1);
}

TEST_F(GainAdaptiveTest, RecomputesWhenSetWithTheSameError) {
  Entity& g = gain(1.0, 1.0, 0.0);
  EXPECT_EQ(gainAt(0.5), 1.0);
  g.call("set", {Value(3.0), Value(3.0), Value(0.0)});
  EXPECT_EQ(num("G.gain", t_), 3.0) << "the coefficients are a signal the gain depends on";
}

TEST_F(GainAdaptiveTest, SetByPointPassesThroughThePoint) {
  Entity& g = create("GainAdaptive", "G");
  g.call("setByPoint", {Value(4.0), Value(1.0), Value(0.2), Value(0.25)});
  EXPECT_NEAR(gainAt(0.2), 1.0 + 0.25 * 3.0, 1e-14);
  EXPECT_EQ(gainAt(0.0), 4.0);
}

TEST_F(GainAdaptiveTest, RefusesGainsThatWouldDiverge) {
  Entity& g = create("GainAdaptive", "G");
  std::string m;
  EXPECT_EQ(codeOf(
                [&] {
                  g.call("set", {Value(1.0), Value(2.0), Value(1.0)});
                },
                &m),
            ErrorCode::InvalidArgument);
  EXPECT_NE(m.find("slope 1 must have the sign of g0 - ginf = -1"), std::string::npos) << m;
  EXPECT_EQ(codeOf(
                [&] {
                  g.call("set", {Value(-1.0), Value(0.0), Value(1.0)});
                },
                &m),
            ErrorCode::InvalidArgument);
  EXPECT_NE(m.find("gains must be >= 0"), std::string::npos) << m;
  EXPECT_EQ(codeOf(
                [&] {
                  g.call("setByPoint", {Value(2.0), Value(1.0), Value(0.1), Value(1.0)});
                },
                &m),
            ErrorCode::InvalidArgument);
  EXPECT_NE(m.find("0 < percentage < 1"), std::string::npos) << m;
  // A gain that decreases towards ginf from below is fine: g0 < ginf with a negative slope.
  g.call("set", {Value(1.0), Value(2.0), Value(-1.0)});
  g.signal("error").setValue(Value(Vector(Vector::Constant(1, 1e3))));
  EXPECT_NEAR(num("G.gain", 0), 2.0, 1e-15);
}

TEST_F(GainAdaptiveTest, ParamsConfigureItAndCurrentParamsReportTheLastSet) {
  Entity& g = create("GainAdaptive", "G");
  Params p;
  p.set("g0", 3.0);
  p.set("ginf", 0.3);
  p.set("slope", 2.0);
  g.applyParams(p);
  EXPECT_NEAR(gainAt(0.4), 2.7 * std::exp(-2.0 / 2.7 * 0.4) + 0.3, 1e-14);
  g.call("set", {Value(1.3), Value(0.1), Value(0.6)});
  const Params now = g.currentParams();
  EXPECT_EQ(now.getDouble("g0"), 1.3);
  EXPECT_EQ(now.getDouble("ginf"), 0.1);
  EXPECT_EQ(now.getDouble("slope"), 0.6);
}

}  // namespace
}  // namespace sot::test
