#include "pendulum_model.hpp"

#include <Eigen/LU>
#include <cmath>

namespace sot::tutorial {

State pendulumDerivative(const PendulumParameters& p, const State& s, double force) {
  const double th = s(1);
  const double dth = s(3);
  const double c = std::cos(th);
  const double sn = std::sin(th);
  const double m = p.pendulumMass;
  const double l = p.length;
  // Lagrange's equations:
  //   (M + m) ddx + m l cos(th) ddth = F + m l sin(th) dth^2
  //   cos(th) ddx + l ddth           = g sin(th)
  const double a11 = p.cartMass + m;
  const double a12 = m * l * c;
  const double a21 = c;
  const double a22 = l;
  const double b1 = force + m * l * sn * dth * dth;
  const double b2 = p.gravity * sn;
  const double det = a11 * a22 - a12 * a21;
  State d;
  d << s(2), dth, (b1 * a22 - a12 * b2) / det, (a11 * b2 - a21 * b1) / det;
  return d;
}

State pendulumStep(const PendulumParameters& p, const State& s, double force, double dt) {
  const State k1 = pendulumDerivative(p, s, force);
  const State k2 = pendulumDerivative(p, s + 0.5 * dt * k1, force);
  const State k3 = pendulumDerivative(p, s + 0.5 * dt * k2, force);
  const State k4 = pendulumDerivative(p, s + dt * k3, force);
  return s + dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

Linearisation pendulumLinearisation(const PendulumParameters& p) {
  const double M = p.cartMass;
  const double m = p.pendulumMass;
  const double l = p.length;
  const double g = p.gravity;
  Linearisation lin;
  lin.A.setZero();
  lin.A(0, 2) = 1.0;
  lin.A(1, 3) = 1.0;
  lin.A(2, 1) = -m * g / M;
  lin.A(3, 1) = (M + m) * g / (M * l);
  lin.B << 0.0, 0.0, 1.0 / M, -1.0 / (M * l);
  return lin;
}

Eigen::RowVector4d placePoles(const Linearisation& lin, const Eigen::Vector4d& poles) {
  const Eigen::Matrix4d& A = lin.A;
  Eigen::Matrix4d ctrb;
  ctrb << lin.B, A * lin.B, A * A * lin.B, A * A * A * lin.B;
  // Desired characteristic polynomial prod(s - p_i), evaluated at A.
  Eigen::Matrix4d phi = Eigen::Matrix4d::Identity();
  for (int i = 0; i < 4; ++i) phi = phi * (A - poles(i) * Eigen::Matrix4d::Identity());
  Eigen::RowVector4d last(0.0, 0.0, 0.0, 1.0);
  return last * ctrb.inverse() * phi;
}

}  // namespace sot::tutorial
