#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <random>

#include "pendulum_model.hpp"

namespace sot::tutorial {
namespace {

PendulumParameters unusual() {
  PendulumParameters p;
  p.cartMass = 2.3;
  p.pendulumMass = 0.4;
  p.length = 0.8;
  return p;
}

/// Central finite differences of the nonlinear model at the upright equilibrium.
Linearisation finiteDifferences(const PendulumParameters& p) {
  constexpr double h = 1e-6;
  Linearisation lin;
  for (int i = 0; i < 4; ++i) {
    State dp = State::Zero();
    dp(i) = h;
    lin.A.col(i) = (pendulumDerivative(p, dp, 0) - pendulumDerivative(p, -dp, 0)) / (2 * h);
  }
  lin.B = (pendulumDerivative(p, State::Zero(), h) - pendulumDerivative(p, State::Zero(), -h)) /
          (2 * h);
  return lin;
}

TEST(PendulumModel, LinearisationMatchesFiniteDifferences) {
  for (const PendulumParameters& p : {PendulumParameters{}, unusual()}) {
    Linearisation closed = pendulumLinearisation(p);
    Linearisation numeric = finiteDifferences(p);
    EXPECT_LT((closed.A - numeric.A).cwiseAbs().maxCoeff(), 1e-7) << closed.A << "\n" << numeric.A;
    EXPECT_LT((closed.B - numeric.B).cwiseAbs().maxCoeff(), 1e-7);
  }
}

TEST(PendulumModel, EquilibriumAndHangingDown) {
  PendulumParameters p;
  EXPECT_EQ(pendulumDerivative(p, State::Zero(), 0), State::Zero());
  State down(0, M_PI, 0, 0);
  EXPECT_LT(pendulumDerivative(p, down, 0).cwiseAbs().maxCoeff(), 1e-12);
}

/// Energy of the cart-pole, written independently of the equations of motion.
double energy(const PendulumParameters& p, const State& s) {
  const double vx = s(2) + p.length * std::cos(s(1)) * s(3);
  const double vy = -p.length * std::sin(s(1)) * s(3);
  const double kinetic =
      0.5 * p.cartMass * s(2) * s(2) + 0.5 * p.pendulumMass * (vx * vx + vy * vy);
  return kinetic + p.pendulumMass * p.gravity * p.length * std::cos(s(1));
}

TEST(PendulumModel, FreeMotionConservesEnergy) {
  PendulumParameters p = unusual();
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 5; ++trial) {
    State s(u(rng), 2.0 * u(rng), u(rng), 2.0 * u(rng));
    const double e0 = energy(p, s);
    for (int i = 0; i < 2000; ++i) s = pendulumStep(p, s, 0.0, 0.001);
    EXPECT_NEAR(energy(p, s), e0, 1e-8 * std::max(1.0, std::abs(e0)));
  }
}

TEST(PendulumModel, RungeKuttaConvergesAtFourthOrder) {
  PendulumParameters p;
  State s0(0, 0.5, 0, 0);
  auto integrate = [&](int steps) {
    State s = s0;
    for (int i = 0; i < steps; ++i) s = pendulumStep(p, s, 0.3, 1.0 / steps);
    return s;
  };
  State reference = integrate(20000);
  double e1 = (integrate(100) - reference).norm();
  double e2 = (integrate(200) - reference).norm();
  EXPECT_NEAR(std::log2(e1 / e2), 4.0, 0.3);
}

TEST(PendulumModel, PolePlacementPlacesThePoles) {
  for (const PendulumParameters& p : {PendulumParameters{}, unusual()}) {
    Linearisation lin = pendulumLinearisation(p);
    Eigen::Vector4d poles(-1.0, -2.0, -3.0, -4.0);
    Eigen::RowVector4d k = placePoles(lin, poles);
    Eigen::Matrix4d closed = lin.A - lin.B * k;
    Eigen::VectorXcd eig = Eigen::EigenSolver<Eigen::Matrix4d>(closed).eigenvalues();
    std::vector<double> re;
    for (int i = 0; i < 4; ++i) {
      EXPECT_NEAR(eig(i).imag(), 0.0, 1e-6);
      re.push_back(eig(i).real());
    }
    std::sort(re.begin(), re.end());
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(re[i], -4.0 + i, 1e-6);
  }
}

TEST(PendulumModel, PolePlacementMatchesHandDerivedGains) {
  // With M = m = l = 1 the closed-loop polynomial is
  // s^4 + (k3 - k4) s^3 + (k1 - k2 - 2g) s^2 - g k3 s - g k1; poles all at -2 give
  // s^4 + 8 s^3 + 24 s^2 + 32 s + 16.
  PendulumParameters p;
  const double g = p.gravity;
  Eigen::RowVector4d expected;
  expected(0) = -16.0 / g;
  expected(2) = -32.0 / g;
  expected(1) = expected(0) - 2.0 * g - 24.0;
  expected(3) = expected(2) - 8.0;
  Eigen::RowVector4d k = placePoles(pendulumLinearisation(p), Eigen::Vector4d::Constant(-2.0));
  EXPECT_LT((k - expected).cwiseAbs().maxCoeff(), 1e-9) << k << "\n" << expected;
}

}  // namespace
}  // namespace sot::tutorial
