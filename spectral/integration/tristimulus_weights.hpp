#pragma once
// Weights on wavelength nodes: tristimulus = matrix · S(λ_i), a 3 x N matrix on N nodes λ_i.
// The one type of every linear rule that turns spectra into three channels: CIE 015 summation
// and ASTM E308 (tristimulus.hpp), brute force, ASTM E2022 and Gaussian quadrature
// (wavelength_rule.hpp), random hero-wavelength rules (hero_wavelength.hpp), the grids the
// renderer integrates on (spectral_grid.hpp) and the paper's colours (paper_colours.hpp).
//
// Normalisation: k scales the matrix so that the white, matrix · (1, ..., 1), has a chosen
// luminance through the luminance row l of the channels ((0, 1, 0) for x̄ȳz̄;
// (0.17697, 0.81240, 0.01063) for CIE 1931 r̄ḡb̄): 100 for CIE 015 / ASTM E308 tristimulus
// values (the perfect reflecting diffuser has Y = 100), 1 for point rules applied to products
// of spectra (the equal-energy spectrum E = 1 has luminance 1).

#include <Eigen/Core>
#include <span>
#include <string>
#include <vector>

#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"

namespace specshade {

struct TristimulusWeights {
  std::string name;                   // describes the rule in messages
  SpectralShape shape;                // the uniform grid of the nodes, or the shape spanning them
  std::vector<double> wavelengths_nm;  // nodes λ_i (increasing; non-decreasing for random rules)
  Eigen::Matrix<double, 3, Eigen::Dynamic> matrix;  // 3 x nodes: tristimulus = matrix · S(λ_i)
  double k = 1.0;                                   // normalisation factor folded into matrix
};

// Colour-matching function values at the nodes (nodes x channels), with the table's own
// interpolation and extrapolation. When every node is a wavelength of the table or outside
// it, the rows are selected directly (what every interpolation returns there), at a fraction
// of the cost of the interpolation matrix.
Eigen::MatrixXd cmfs_at(const MultiSpectralDistributions& cmfs, std::span<const double> nodes);

// Illuminant values at the nodes; S ≡ 1 for illuminant == nullptr (the equal-energy E).
Eigen::VectorXd illuminant_at(const SpectralDistribution* illuminant, std::span<const double> nodes);

// Point sampling on a uniform shape, unnormalised (k = 1): W = S(λ_i) c̄(λ_i) Δλ, S ≡ 1 for
// illuminant == nullptr (CIE 015:2018 eq. 7.1-7.3 as a sum). Throws InvalidArgument for an
// invalid shape.
TristimulusWeights point_sampling_weights(const MultiSpectralDistributions& cmfs, const SpectralDistribution* illuminant,
                                          const SpectralShape& shape, std::string name);

// Scales weights.matrix so that the white has luminance white_luminance (l · matrix · 1 =
// white_luminance) and multiplies weights.k by the factor. Throws InvalidArgument naming
// weights.name when the white's luminance is not finite and positive (nodes outside the
// colour-matching functions) or the scaled weights are not finite.
void normalise(TristimulusWeights& weights, const Eigen::RowVector3d& luminance_row, double white_luminance);

// The shape spanning nodes: first to last node, interval their mean spacing (1 nm for a
// single node). nodes must not be empty.
SpectralShape spanning_shape(const std::vector<double>& nodes);

}  // namespace specshade
