#include "spectral/integration/gauss_quadrature.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>
#include <string>

#include "spectral/errors.hpp"

namespace specshade {

QuadratureRule gauss_quadrature_discrete(std::span<const double> points, std::span<const double> weights,
                                         std::size_t k) {
  const std::string who = "gauss_quadrature_discrete";
  if (points.size() != weights.size() || points.empty())
    throw InvalidArgument(who + ": " + std::to_string(points.size()) + " points and " + std::to_string(weights.size()) +
                          " weights (expected the same, non-zero count)");
  std::size_t positive = 0;
  double mu0 = 0.0;
  for (std::size_t j = 0; j < points.size(); ++j) {
    if (!std::isfinite(points[j]) || !std::isfinite(weights[j]) || weights[j] < 0.0)
      throw InvalidArgument(who + ": point " + std::to_string(j) + " has a non-finite position or a negative weight");
    if (j > 0 && !(points[j] > points[j - 1]))
      throw InvalidArgument(who + ": points must be strictly increasing (index " + std::to_string(j) + ")");
    if (weights[j] > 0.0) ++positive;
    mu0 += weights[j];
  }
  if (k < 1 || k > positive)
    throw InvalidArgument(who + ": k = " + std::to_string(k) + " nodes need 1 <= k <= " + std::to_string(positive) +
                          " (the number of points with positive weight)");

  // Work on t = (x - centre) / half_width in [-1, 1] for conditioning.
  const double centre = 0.5 * (points.front() + points.back());
  const double half_width = points.size() > 1 ? 0.5 * (points.back() - points.front()) : 1.0;
  const auto n = static_cast<Eigen::Index>(points.size());
  const auto kk = static_cast<Eigen::Index>(k);
  Eigen::VectorXd t(n), q0(n);
  for (Eigen::Index j = 0; j < n; ++j) {
    t[j] = (points[static_cast<std::size_t>(j)] - centre) / half_width;
    q0[j] = std::sqrt(weights[static_cast<std::size_t>(j)]);
  }

  // Lanczos: Q has orthonormal columns q_0 .. q_{k-1}; diag(t) Q = Q J + β_k q_k e_kᵀ.
  Eigen::MatrixXd Q(n, kk);
  Q.col(0) = q0 / q0.norm();
  Eigen::VectorXd alpha(kk), beta = Eigen::VectorXd::Zero(kk);
  for (Eigen::Index i = 0; i < kk; ++i) {
    Eigen::VectorXd v = t.cwiseProduct(Q.col(i));
    alpha[i] = Q.col(i).dot(v);
    if (i + 1 == kk) break;
    v -= alpha[i] * Q.col(i);
    if (i > 0) v -= beta[i - 1] * Q.col(i - 1);
    // Full reorthogonalisation, twice ("twice is enough": Kahan, Parlett 1980).
    for (int pass = 0; pass < 2; ++pass) v -= Q.leftCols(i + 1) * (Q.leftCols(i + 1).transpose() * v);
    beta[i] = v.norm();
    if (!(beta[i] > 0.0))
      throw InvalidArgument(who + ": the Lanczos process broke down at step " + std::to_string(i + 1) +
                            " (fewer than k distinct points carry weight)");
    Q.col(i + 1) = v / beta[i];
  }

  Eigen::MatrixXd J = Eigen::MatrixXd::Zero(kk, kk);
  for (Eigen::Index i = 0; i < kk; ++i) {
    J(i, i) = alpha[i];
    if (i + 1 < kk) J(i, i + 1) = J(i + 1, i) = beta[i];
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(J);
  if (eigen.info() != Eigen::Success) throw InvalidArgument(who + ": the Jacobi matrix eigensolver did not converge");

  QuadratureRule rule;
  rule.nodes.resize(k);
  rule.weights.resize(k);
  for (Eigen::Index i = 0; i < kk; ++i) {  // eigenvalues are sorted increasing
    const double v0 = eigen.eigenvectors()(0, i);
    rule.nodes[static_cast<std::size_t>(i)] = centre + half_width * eigen.eigenvalues()[i];
    rule.weights[static_cast<std::size_t>(i)] = mu0 * v0 * v0;
  }
  return rule;
}

}  // namespace specshade
