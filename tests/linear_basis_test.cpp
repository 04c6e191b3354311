// Peercy 1993 linear bases (spectral/integration/linear_basis.hpp): orthonormality, the full basis
// reproducing brute force exactly, the product operator, and errors falling with m.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "cie1931_observer.hpp"
#include "colorchecker.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/integration/linear_basis.hpp"
#include "spectral/integration/wavelength_rule.hpp"

namespace specshade {
namespace {

using test_support::kY;
using test_support::xyz;
using test_support::colorchecker;
const MultiSpectralDistributions& tcs() { return dataset("reflectances/cie_cri_tcs.csv").distributions; }
Eigen::VectorXd on(const SpectralDistribution& sd, const SpectralShape& shape) {
  const auto v = sd.sample(shape.wavelengths_nm());
  return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

TEST(LinearBasis, FullBasisReproducesBruteForce) {
  const SpectralShape shape{380, 780, 5};  // 81 bands, 14 training spectra: the complement completes B
  const LinearBasis basis = linear_basis(tcs(), shape, shape.size());
  ASSERT_EQ(component_count(basis), 81u);
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(81, 81);
  EXPECT_LE((basis.vectors.transpose() * basis.vectors - I).cwiseAbs().maxCoeff(), 1e-12);
  const TristimulusWeights brute = brute_force_rule(xyz(), kY, 380, 780, 5);
  const Eigen::Matrix3Xd T = tristimulus_matrix(basis, xyz(), kY);
  const Eigen::VectorXd light = on(illuminant("F11"), shape);
  const Eigen::VectorXd ell = project(basis, light);
  double worst = 0.0;
  for (std::size_t p = 0; p < colorchecker().channel_count(); ++p) {
    const Eigen::VectorXd r = on(colorchecker().channel(p), shape);
    const Eigen::Vector3d expected = brute.matrix * r.cwiseProduct(light);
    const Eigen::Vector3d peercy = T * (product_matrix(basis, r) * ell);
    worst = std::max(worst, (peercy - expected).cwiseAbs().maxCoeff() / expected.cwiseAbs().maxCoeff());
  }
  EXPECT_LE(worst, 1e-12);
  EXPECT_LE((reconstruct(basis, ell) - light).cwiseAbs().maxCoeff(), 1e-12 * light.maxCoeff());
}

TEST(LinearBasis, ProductMatrixIsSymmetricAndScalesForAConstant) {
  const SpectralShape shape{380, 780, 1};
  const LinearBasis basis = linear_basis(tcs(), shape, 6);
  const Eigen::MatrixXd R = product_matrix(basis, on(colorchecker().channel("red"), shape));
  EXPECT_LE((R - R.transpose()).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::MatrixXd half = product_matrix(basis, Eigen::VectorXd::Constant(401, 0.5));
  EXPECT_LE((half - 0.5 * Eigen::MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), 1e-14);
  // Signs: every vector sums to >= 0; the first is the mean-like, all-positive one.
  for (Eigen::Index i = 0; i < basis.vectors.cols(); ++i) EXPECT_GE(basis.vectors.col(i).sum(), 0.0);
  EXPECT_GT(basis.vectors.col(0).minCoeff(), 0.0);
}

TEST(LinearBasis, ErrorsFallWithTheNumberOfComponents) {
  const SpectralShape shape{380, 780, 1};
  const Eigen::MatrixXd training = tcs().aligned(shape).values();
  // Training set: the residual of the (normalised) spectra falls monotonically to ~0 at the rank.
  Eigen::MatrixXd A = training;
  for (Eigen::Index j = 0; j < A.cols(); ++j) A.col(j).normalize();
  double previous = 1e300;
  for (std::size_t m = 1; m <= 14; ++m) {
    const LinearBasis basis = linear_basis(training, shape, m);
    const double residual = (A - basis.vectors * (basis.vectors.transpose() * A)).norm();
    EXPECT_LT(residual, previous) << m;
    previous = residual;
  }
  EXPECT_LT(previous, 1e-12);
  // The ColorChecker (not trained on) under D65: XYZ error of T (R ℓ) against brute force.
  const TristimulusWeights brute = brute_force_rule(xyz(), kY, 380, 780, 1);
  const Eigen::VectorXd light = on(illuminant("D65"), shape) / 100.0;
  Eigen::MatrixXd with_light(401, 15);
  with_light.leftCols(14) = light.asDiagonal() * training;
  with_light.col(14) = light;
  std::vector<double> errors;
  for (std::size_t m : {3u, 6u, 9u, 12u}) {
    const LinearBasis basis = linear_basis(with_light, shape, m);
    const Eigen::Matrix3Xd T = tristimulus_matrix(basis, xyz(), kY);
    const Eigen::VectorXd ell = project(basis, light);
    double sum = 0.0;
    for (std::size_t p = 0; p < colorchecker().channel_count(); ++p) {
      const Eigen::VectorXd r = on(colorchecker().channel(p), shape);
      sum += (T * (product_matrix(basis, r) * ell) - brute.matrix * r.cwiseProduct(light)).norm();
    }
    errors.push_back(sum / static_cast<double>(colorchecker().channel_count()));
  }
  std::printf("[ measured ] Peercy, ColorChecker under D65 (trained on TCS x D65 + D65): mean |dXYZ| (Y of E = 1) "
              "m = 3, 6, 9, 12: %.2e %.2e %.2e %.2e\n",
              errors[0], errors[1], errors[2], errors[3]);
  for (std::size_t i = 1; i < errors.size(); ++i) EXPECT_LT(errors[i], errors[i - 1]) << i;
}

TEST(LinearBasis, LeftSingularVectorsOfAKnownMatrix) {
  // A = U diag(3, 2) Vᵀ with U the first two columns of a 3 x 3 rotation about z by 30° and
  // V = I: singular values 3 and 2 exactly, left singular vectors ±U.
  const double c = std::sqrt(3.0) / 2.0, s = 0.5;
  Eigen::MatrixXd U(3, 2);
  U << c, -s, s, c, 0.0, 0.0;
  const Eigen::MatrixXd A = U * Eigen::Vector2d(3.0, 2.0).asDiagonal();
  const LeftSingularVectors thin = left_singular_vectors(A, false);
  ASSERT_EQ(thin.vectors.rows(), 3);
  ASSERT_EQ(thin.vectors.cols(), 2);
  EXPECT_NEAR(thin.singular_values(0), 3.0, 1e-14);
  EXPECT_NEAR(thin.singular_values(1), 2.0, 1e-14);
  for (Eigen::Index j = 0; j < 2; ++j) EXPECT_NEAR(std::abs(thin.vectors.col(j).dot(U.col(j))), 1.0, 1e-14) << j;
  // The full U completes the basis with the third axis.
  const LeftSingularVectors full = left_singular_vectors(A, true);
  ASSERT_EQ(full.vectors.cols(), 3);
  EXPECT_NEAR(std::abs(full.vectors(2, 2)), 1.0, 1e-14);
  EXPECT_LE((full.vectors.transpose() * full.vectors - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), 1e-14);
}

TEST(LinearBasis, RejectsBadArguments) {
  const SpectralShape shape{380, 780, 5};
  const Eigen::MatrixXd training = tcs().aligned(shape).values();
  EXPECT_THROW(linear_basis(training, shape, 0), InvalidArgument);
  EXPECT_THROW(linear_basis(training, shape, 82), InvalidArgument);
  EXPECT_THROW(linear_basis(training.topRows(80), shape, 3), InvalidArgument);
  Eigen::MatrixXd zero = training;
  zero.col(2).setZero();
  EXPECT_THROW(linear_basis(zero, shape, 3), InvalidArgument);
  const LinearBasis basis = linear_basis(training, shape, 3);
  EXPECT_THROW(project(basis, Eigen::VectorXd::Ones(80)), InvalidArgument);
  EXPECT_THROW(product_matrix(basis, Eigen::VectorXd::Ones(82)), InvalidArgument);
  EXPECT_THROW(reconstruct(basis, Eigen::VectorXd::Ones(4)), InvalidArgument);
}

}  // namespace
}  // namespace specshade
