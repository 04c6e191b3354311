#pragma once
// Linear colour representations (M. S. Peercy, "Linear color representations for full
// spectral rendering", SIGGRAPH 93): spectra on a grid written as m coefficients on
// orthonormal basis vectors B (bands x m, BᵀB = I),
//
//   light  ℓ = Bᵀ l                        (projection)
//   surface R = Bᵀ diag(r) B               (m x m: the reflection of any light in the basis)
//   colour  T = W B                        (3 x m, W the brute-force weights on the grid)
//
// so the colour of a light l reflected by r is T · (R · ℓ), and m = bands reproduces brute
// force on the grid exactly (B Bᵀ = I). The basis is the characteristic-vector analysis Peercy
// uses: the left singular vectors of the training spectra, each normalised to unit
// Euclidean norm so every spectrum counts alike, not mean-centred (the first vector carries
// the mean). Beyond the rank of the training set the full SVD's orthonormal complement
// continues the basis, so any m ≤ bands is valid. Signs: each vector has a non-negative sum.

#include <Eigen/Core>
#include <cstddef>

#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"

namespace specshade {

struct LinearBasis {
  SpectralShape shape;              // grid of the basis vectors
  Eigen::MatrixXd vectors;          // bands x m, orthonormal columns in decreasing importance
  Eigen::VectorXd singular_values;  // of the normalised training matrix (min(bands, spectra) values)
};

// The left singular vectors of A (rows x min(rows, cols); rows x rows with full_u) and its
// min(rows, cols) singular values in decreasing order. The one SVD of the library: Eigen's
// JacobiSVD (column-pivoting QR preconditioner), instantiated in linear_basis.cpp only.
// JacobiSVD rather than BDCSVD: as accurate or more, fast enough at the sizes here (at most
// a few hundred bands by a few thousand spectra), and 26 s to compile instead of 65 s (GCC 12
// -O3; 134 s under ASan), the longest translation unit of the build.
struct LeftSingularVectors {
  Eigen::MatrixXd vectors;
  Eigen::VectorXd singular_values;
};
LeftSingularVectors left_singular_vectors(const Eigen::MatrixXd& A, bool full_u);

// Basis of m vectors from training spectra given on shape (one column each, bands rows).
// Needs 1 <= m <= bands, finite values, no all-zero column. Throws InvalidArgument.
LinearBasis linear_basis(const Eigen::Ref<const Eigen::MatrixXd>& training_on_shape, const SpectralShape& shape,
                         std::size_t m);
// The same for distributions aligned to shape (their own interpolation and extrapolation).
LinearBasis linear_basis(const MultiSpectralDistributions& training, const SpectralShape& shape, std::size_t m);

std::size_t component_count(const LinearBasis& basis);

// Coefficients Bᵀ s (m) of a spectrum on basis.shape, and the spectrum B c they represent.
Eigen::VectorXd project(const LinearBasis& basis, const Eigen::Ref<const Eigen::VectorXd>& spectrum_on_shape);
Eigen::VectorXd reconstruct(const LinearBasis& basis, const Eigen::Ref<const Eigen::VectorXd>& coefficients);

// Peercy's product operator Bᵀ diag(s) B (m x m, symmetric) of a spectrum on basis.shape:
// coefficients of s · x are product_matrix(s) · (coefficients of x), up to the projection.
Eigen::MatrixXd product_matrix(const LinearBasis& basis, const Eigen::Ref<const Eigen::VectorXd>& spectrum_on_shape);

// T = W B (3 x m) with W the brute_force_rule weights of cmfs on basis.shape (normalised so
// that E = 1 has luminance 1).
Eigen::Matrix<double, 3, Eigen::Dynamic> tristimulus_matrix(const LinearBasis& basis,
                                                            const MultiSpectralDistributions& cmfs,
                                                            const Eigen::RowVector3d& luminance_row);

}  // namespace specshade
