#pragma once

#include <Eigen/Core>
#include <hierarchical_solver.hpp>
#include <random>
#include <vector>

// Independent references for the solver tests, written from the seed's formulas with SVD
// pseudo-inverses (Eigen's JacobiSVD), sharing no code with the solver.

namespace sot::solver::test {

using Eigen::Index;

/// A level owning its data; view() is what the solver takes.
struct OwnedLevel {
  Matrix A;
  Vector lower, upper;
  Level view() const { return Level::bounds(A, lower, upper); }
};

std::vector<Level> views(const std::vector<OwnedLevel>& levels);

/// A^+ from the SVD, singular values at most `threshold` taken as 0.
Matrix pseudoInverse(const Matrix& a, double threshold = 1e-9);
/// (A^T A + mu^2 I)^-1 A^T on the singular values above `threshold`: s / (s^2 + mu^2).
Matrix dampedPseudoInverse(const Matrix& a, double mu, double threshold = 1e-9);
/// The number of singular values above `threshold`.
Index svdRank(const Matrix& a, double threshold = 1e-9);

/// The seed's cascade: x_k = x_{k-1} + (J_k P_{k-1})^+ (b_k - J_k x_{k-1}),
/// P_k = P_{k-1} - (J_k P_{k-1})^+ (J_k P_{k-1}), then x = x_p + P_p (target - x_p). With
/// mu > 0 the step uses the damped inverse of J_k P_{k-1}, the projector still the exact one.
/// `ranks`, when given, receives rank(J_k P_{k-1}) per level.
Vector pseudoInverseCascade(const std::vector<Matrix>& J, const std::vector<Vector>& b,
                            const Vector* target = nullptr, double mu = 0.0,
                            std::vector<Index>* ranks = nullptr);

/// Per level, the norm of its equality residuals and bound violations at x; then ||x||.
std::vector<double> lexicographicCost(const std::vector<OwnedLevel>& levels, const Vector& x);
/// True when cost a is lexicographically below b (entries within `tolerance` tie).
bool lexicographicallyBelow(const std::vector<double>& a, const std::vector<double>& b,
                            double tolerance = 1e-9);

/// The lexicographic optimum by enumeration: every inequality row inactive, at its lower or at
/// its upper bound (3^N combinations); each combination's equality hierarchy (the active rows
/// as equalities at their level) solved by the cascade; the lexicographically best point kept.
Vector bruteForce(const std::vector<OwnedLevel>& levels, Index n);

/// J = U V with U m x rank and V rank x n Gaussian (rank-deficient when rank < m).
Matrix randomMatrix(std::mt19937& rng, Index m, Index n, Index rank);
Vector randomVector(std::mt19937& rng, Index m);
OwnedLevel equalityLevel(Matrix J, Vector b);

}  // namespace sot::solver::test
