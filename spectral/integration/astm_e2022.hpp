#pragma once
// Tristimulus weighting factors of ASTM E2022-11 (Lagrange interpolating weights for a
// measurement interval of n nm, built from 1 nm colour-matching functions and illuminant) and
// the 20 nm -> 10 nm interpolation of ASTM E308-15. The results match colour-science
// 0.4.6 (lagrange_coefficients_ASTME2022, tristimulus_weighting_factors_ASTME2022 and the
// mi_20nm_interpolation_method of sd_to_XYZ_ASTME308).
//
// Every table here is linear in the measured values, so each is a matrix; tristimulus.hpp
// folds them into TristimulusWeights.

#include <Eigen/Core>
#include <cstddef>

namespace specshade {

// Lagrange basis polynomials L_0(r) ... L_{n-1}(r) for the nodes 0, 1, ..., n-1 evaluated at r
// (colour-science's colour.algebra.lagrange_coefficients). n >= 1.
Eigen::VectorXd lagrange_coefficients(double r, std::size_t n);

// Which measurement interval the coefficients are for (ASTM E2022-11):
enum class LagrangeInterval {
  Boundary,  // first / last interval: 3-point (quadratic) interpolation on nodes 0, 1, 2
  Inner,     // inner intervals: 4-point (cubic) interpolation on nodes 0..3, for 1 < r < 2
};

// Coefficients for the interval_nm - 1 wavelengths strictly inside one measurement interval
// (rows, r = 1/n ... (n-1)/n; shifted by 1 for Inner) on the 3 (Boundary) or 4 (Inner) nodes
// (columns). interval_nm >= 2, else InvalidArgument.
Eigen::MatrixXd lagrange_coefficients_ASTME2022(std::size_t interval_nm, LagrangeInterval type);

// Unnormalised tristimulus weighting factors W of ASTM E2022-11 (no k applied): row m is the
// weight of the sample value at measurement wavelength start + m * interval_nm, column c the
// channel of the colour-matching functions. cmfs_1nm (rows: 1 nm wavelengths start, start+1,
// ..., columns: channels) and illuminant_1nm (same rows) are the 1 nm tables; a final
// incomplete interval (rows beyond the last measurement wavelength) is added to the last weight
// (a constant extension of the sample). Needs interval_nm >= 2 and at least three
// measurement wavelengths, else InvalidArgument.
//
// Equivalent to W = (S ∘ c̄)ᵀ · L with L the 1 nm x measured Lagrange interpolation matrix
// (lagrange_interpolation_matrix_ASTME2022 below).
Eigen::MatrixXd tristimulus_weighting_factors_ASTME2022(const Eigen::Ref<const Eigen::MatrixXd>& cmfs_1nm,
                                                        const Eigen::Ref<const Eigen::VectorXd>& illuminant_1nm,
                                                        std::size_t interval_nm);

// L (count_1nm x measured): values at the 1 nm wavelengths from values at the measurement
// wavelengths with the E2022 rule (3-point Lagrange in the first and last interval, 4-point
// inside, constant beyond the last measurement wavelength). For tests and diagnostics.
Eigen::MatrixXd lagrange_interpolation_matrix_ASTME2022(std::size_t count_1nm, std::size_t interval_nm);

// ASTM E308-15 interpolation of 20 nm data to 10 nm (count_20nm >= 3, else
// InvalidArgument): returns M ((2 count_20nm - 1) x count_20nm) with values_10nm = M ·
// values_20nm. Measured points are kept; a midpoint is (3 R1 + 6 R2 - R3) / 8 in the first
// interval (mirrored in the last) and (-R_{i-1} + 9 R_i + 9 R_{i+1} - R_{i+2}) / 16 inside.
Eigen::MatrixXd interpolation_matrix_ASTME308_20nm_to_10nm(std::size_t count_20nm);

}  // namespace specshade
