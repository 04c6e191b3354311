#include "spectral/integration/linear_basis.hpp"

#include <Eigen/SVD>
#include <string>
#include <utility>

#include "spectral/errors.hpp"
#include "spectral/integration/wavelength_rule.hpp"

namespace specshade {

namespace {

void check_spectrum(const LinearBasis& basis, Eigen::Index rows, const char* who) {
  if (rows != basis.vectors.rows())
    throw InvalidArgument(std::string(who) + ": " + std::to_string(rows) + " values for the " +
                          std::to_string(basis.vectors.rows()) + " wavelengths of " + basis.shape.to_string());
}

}  // namespace

LeftSingularVectors left_singular_vectors(const Eigen::MatrixXd& A, bool full_u) {
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(A, full_u ? Eigen::ComputeFullU : Eigen::ComputeThinU);
  return {svd.matrixU(), svd.singularValues()};
}

LinearBasis linear_basis(const Eigen::Ref<const Eigen::MatrixXd>& training_on_shape, const SpectralShape& shape,
                         std::size_t m) {
  shape.validate();
  const auto bands = static_cast<Eigen::Index>(shape.size());
  if (training_on_shape.rows() != bands)
    throw InvalidArgument("linear_basis: training spectra have " + std::to_string(training_on_shape.rows()) +
                          " values, " + shape.to_string() + " has " + std::to_string(bands) + " wavelengths");
  if (training_on_shape.cols() < 1) throw InvalidArgument("linear_basis: no training spectra");
  if (m < 1 || m > static_cast<std::size_t>(bands))
    throw InvalidArgument("linear_basis: m = " + std::to_string(m) + " components need 1 <= m <= " +
                          std::to_string(bands) + " (the bands of " + shape.to_string() + ")");
  if (!training_on_shape.allFinite()) throw InvalidArgument("linear_basis: non-finite training values");
  Eigen::MatrixXd A = training_on_shape;
  for (Eigen::Index j = 0; j < A.cols(); ++j) {
    const double norm = A.col(j).norm();
    if (!(norm > 0.0)) throw InvalidArgument("linear_basis: training spectrum " + std::to_string(j) + " is all zero");
    A.col(j) /= norm;
  }
  // Full U (the orthonormal complement continues the basis) only when m exceeds the spectra.
  const bool full = static_cast<Eigen::Index>(m) > A.cols();
  LeftSingularVectors svd = left_singular_vectors(A, full);
  LinearBasis basis;
  basis.shape = shape;
  basis.vectors = svd.vectors.leftCols(static_cast<Eigen::Index>(m));
  basis.singular_values = std::move(svd.singular_values);
  for (Eigen::Index i = 0; i < basis.vectors.cols(); ++i)
    if (basis.vectors.col(i).sum() < 0.0) basis.vectors.col(i) *= -1.0;
  return basis;
}

LinearBasis linear_basis(const MultiSpectralDistributions& training, const SpectralShape& shape, std::size_t m) {
  shape.validate();
  return linear_basis(training.aligned(shape).values(), shape, m);
}

std::size_t component_count(const LinearBasis& basis) { return static_cast<std::size_t>(basis.vectors.cols()); }

Eigen::VectorXd project(const LinearBasis& basis, const Eigen::Ref<const Eigen::VectorXd>& spectrum_on_shape) {
  check_spectrum(basis, spectrum_on_shape.rows(), "project");
  return basis.vectors.transpose() * spectrum_on_shape;
}

Eigen::VectorXd reconstruct(const LinearBasis& basis, const Eigen::Ref<const Eigen::VectorXd>& coefficients) {
  if (coefficients.rows() != basis.vectors.cols())
    throw InvalidArgument("reconstruct: " + std::to_string(coefficients.rows()) + " coefficients for " +
                          std::to_string(basis.vectors.cols()) + " basis vectors");
  return basis.vectors * coefficients;
}

Eigen::MatrixXd product_matrix(const LinearBasis& basis, const Eigen::Ref<const Eigen::VectorXd>& spectrum_on_shape) {
  check_spectrum(basis, spectrum_on_shape.rows(), "product_matrix");
  return basis.vectors.transpose() * spectrum_on_shape.asDiagonal() * basis.vectors;
}

Eigen::Matrix<double, 3, Eigen::Dynamic> tristimulus_matrix(const LinearBasis& basis,
                                                            const MultiSpectralDistributions& cmfs,
                                                            const Eigen::RowVector3d& luminance_row) {
  const TristimulusWeights rule =
      brute_force_rule(cmfs, luminance_row, basis.shape.start_nm, basis.shape.end_nm, basis.shape.interval_nm);
  return rule.matrix * basis.vectors;
}

}  // namespace specshade
