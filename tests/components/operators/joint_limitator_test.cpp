// JointLimitator: hand-picked cases at both limits, the safety property on random states (a
// joint inside its limits stays inside over dt, and only velocities that would leave are
// zeroed), a floating base with Dynamic's +-max limits, a shorter control, wrong sizes.
#include <limits>

#include "operators_test_support.hpp"

namespace sot::test {
namespace {

Vector vec(std::initializer_list<double> v) {
  Vector out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

class JointLimitatorTest : public ::testing::Test {
 protected:
  Entity& limitator(double dt) {
    Params p;
    p.set("dt", dt);
    return bench_.create("JointLimitator", "jl" + std::to_string(count_++), p);
  }
  Vector control(Entity& jl, const Vector& q, const Vector& lower, const Vector& upper,
                 const Vector& u) {
    bench_.set(jl, "joint", Value(q));
    bench_.set(jl, "lowerJl", Value(lower));
    bench_.set(jl, "upperJl", Value(upper));
    bench_.set(jl, "controlIN", Value(u));
    return bench_.read(jl, "control").asVector();
  }
  OperatorBench bench_;
  int count_ = 0;
};

TEST_F(JointLimitatorTest, AtBothLimits) {
  Entity& jl = limitator(0.01);
  const Vector lower = vec({-1, -1, -1, -1, -1, -1}), upper = vec({1, 1, 1, 1, 1, 1});
  // at upper going up, at upper going down, at lower going down, at lower going up,
  // inside but crossing upper within dt, inside and staying inside.
  const Vector q = vec({1, 1, -1, -1, 0.9995, 0.2});
  const Vector u = vec({0.3, -0.3, -0.4, 0.4, 0.1, -5.0});
  EXPECT_EQ(control(jl, q, lower, upper, u), vec({0, -0.3, 0, 0.4, 0, -5.0}));
  // Velocities that reach a limit exactly at the end of the step pass (binary fractions: the
  // sums are exact).
  Entity& quarter = limitator(0.25);
  EXPECT_EQ(control(quarter, vec({0.5, -0.5}), vec({-1, -1}), vec({1, 1}), vec({2.0, -2.0})),
            vec({2.0, -2.0}));
  EXPECT_EQ(control(quarter, vec({0.5, -0.5}), vec({-1, -1}), vec({1, 1}), vec({2.5, -2.5})),
            vec({0, 0}));
}

TEST_F(JointLimitatorTest, KeepsJointsInsideAndZeroesOnlyWhatWouldLeave) {
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> unit(0.0, 1.0), speed(-3.0, 3.0);
  const double dt = 0.05;
  Entity& jl = limitator(dt);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 7;
    Vector lower(n), upper(n), q(n), u(n);
    for (int i = 0; i < n; ++i) {
      lower(i) = -unit(rng) - 0.1;
      upper(i) = unit(rng) + 0.1;
      q(i) = lower(i) + unit(rng) * (upper(i) - lower(i));
      u(i) = speed(rng);
    }
    const Vector out = control(jl, q, lower, upper, u);
    for (int i = 0; i < n; ++i) {
      const double next = q(i) + dt * out(i);
      EXPECT_TRUE(next >= lower(i) && next <= upper(i)) << trial << " " << i;
      if (out(i) == 0.0 && u(i) != 0.0) {
        const double wanted = q(i) + dt * u(i);
        EXPECT_TRUE(wanted > upper(i) || wanted < lower(i)) << trial << " " << i;
      } else {
        EXPECT_EQ(out(i), u(i));
      }
    }
  }
}

TEST_F(JointLimitatorTest, FloatingBasePassesAndShorterControlsDriveTheLastJoints) {
  constexpr double kMax = std::numeric_limits<double>::max();
  Entity& jl = limitator(0.005);
  const Vector lower = vec({-kMax, -kMax, -kMax, -kMax, -kMax, -kMax, -0.5, -0.5});
  const Vector upper = vec({kMax, kMax, kMax, kMax, kMax, kMax, 0.5, 0.5});
  const Vector q = vec({1e3, -1e3, 0, 3, -3, 10, 0.5, 0.0});
  const Vector u = vec({1e6, -1e6, 5, 40, -40, 1e9, 1.0, 1.0});
  EXPECT_EQ(control(jl, q, lower, upper, u), vec({1e6, -1e6, 5, 40, -40, 1e9, 0.0, 1.0}));
  // A control of the joints only: it applies to the last coordinates of q (upstream's offset).
  EXPECT_EQ(control(jl, q, lower, upper, vec({1.0, 1.0})), vec({0.0, 1.0}));
}

TEST_F(JointLimitatorTest, WrongSizesAreRefusedNamingTheSignal) {
  Entity& jl = limitator(0.005);
  const Vector q = vec({0, 0, 0, 0});
  EXPECT_EQ(errorOf([&] {
              control(jl, q, vec({-1, -1, -1, -1}), vec({1, 1, 1}), q);
            }),
            "signal jl0.upperJl: size 3, expected 4 (the size of joint)");
  EXPECT_EQ(errorOf([&] {
              control(jl, q, vec({-1, -1}), vec({1, 1, 1, 1}), q);
            }),
            "signal jl0.lowerJl: size 2, expected 4 (the size of joint)");
  EXPECT_EQ(errorOf([&] {
              control(jl, q, vec({-1, -1, -1, -1}), vec({1, 1, 1, 1}), vec({0, 0, 0, 0, 0}));
            }),
            "signal jl0.controlIN: size 5, expected at most 4 (the size of joint)");
}

}  // namespace
}  // namespace sot::test
