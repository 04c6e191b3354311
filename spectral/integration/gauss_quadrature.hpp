#pragma once
// Gaussian quadrature for a discrete measure μ = Σ_j w_j δ(x − x_j) (w_j ≥ 0): k nodes x̂_i and
// weights q_i with Σ_i q_i p(x̂_i) = Σ_j w_j p(x_j) for every polynomial p of degree ≤ 2k − 1.
//
// The Jacobi matrix (three-term recurrence of the polynomials orthonormal for μ) is built by
// the Lanczos process on diag(x) started from √w / ‖√w‖, with full reorthogonalisation
// (Gragg & Harrod 1984, "The numerically stable reconstruction of Jacobi matrices from
// spectral data", Numer. Math. 44; Gautschi, "Orthogonal Polynomials: Computation and
// Approximation", 2004, the Lanczos algorithm for discrete measures); nodes and weights are
// its eigenvalues and μ₀ = Σ_j w_j times the squared first components of its eigenvectors
// (Golub & Welsch 1969, "Calculation of Gauss quadrature rules", Math. Comp. 23).

#include <cstddef>
#include <span>
#include <vector>

namespace specshade {

struct QuadratureRule {
  std::vector<double> nodes;    // increasing, strictly inside [min x_j, max x_j] for k ≥ 2
  std::vector<double> weights;  // > 0, summing to Σ_j w_j
};

// The k-point Gauss rule of the measure (points, weights). points finite and strictly
// increasing, weights finite and ≥ 0, same size; 1 ≤ k ≤ the number of positive weights.
// Throws InvalidArgument otherwise.
QuadratureRule gauss_quadrature_discrete(std::span<const double> points, std::span<const double> weights,
                                         std::size_t k);

}  // namespace specshade
