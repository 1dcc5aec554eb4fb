#pragma once

#include <Eigen/Core>

namespace sot::tutorial {

/// Cart-pole: a cart of mass M on a rail, a point mass m at the end of a massless rod of length
/// l pivoting on the cart. State (x, theta, dx, dtheta), theta = 0 upright, positive towards +x.
struct PendulumParameters {
  double cartMass = 1.0;
  double pendulumMass = 1.0;
  double length = 1.0;
  double gravity = 9.81;
};

using State = Eigen::Vector4d;

/// d(state)/dt under a horizontal force on the cart (the exact nonlinear equations).
State pendulumDerivative(const PendulumParameters& p, const State& s, double force);

/// One step of the classical fourth-order Runge-Kutta scheme, force held constant.
State pendulumStep(const PendulumParameters& p, const State& s, double force, double dt);

/// The linearisation about the upright equilibrium, in closed form: ds/dt = A s + B force.
struct Linearisation {
  Eigen::Matrix4d A;
  Eigen::Vector4d B;
};
Linearisation pendulumLinearisation(const PendulumParameters& p);

/// State-feedback gain K (force = -K state) that places the closed-loop poles of (A, B) at
/// `poles` (Ackermann's formula).
Eigen::RowVector4d placePoles(const Linearisation& lin, const Eigen::Vector4d& poles);

}  // namespace sot::tutorial
