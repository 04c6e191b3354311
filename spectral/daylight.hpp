#pragma once
// CIE daylight illuminants at any correlated colour temperature (CIE 015:2018 §4.1.2).

#include <Eigen/Core>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// Chromaticity of CIE daylight at cct_kelvin, 4000 K <= CCT <= 25000 K (CIE 015:2018
// eqs. 4.7-4.9). Throws InvalidArgument outside that range.
Eigen::Vector2d CCT_to_xy_CIE_D(double cct_kelvin);

// S(λ) = S0 + M1 S1 + M2 S2 for the daylight of chromaticity xy (CIE 015:2018 eqs.
// 4.10-4.11), on the 5 nm grid of the basis (300-830 nm, linear interpolation as the CIE
// recommends). round_M (default) rounds M1 and M2 to three decimal places before forming
// S(λ), as CIE 015:2018 §4.1.2 prescribes; false keeps them
// unrounded (colour-science's default), which moves the white of D4000 by ΔZ 0.014.
// S(560 nm) = 100 since S1 and S2 vanish there.
SpectralDistribution sd_CIE_illuminant_D_series(const Eigen::Vector2d& xy, bool round_M = true);

// The daylight of a nominal temperature: D50, D65 are 5000, 6500 K on the old c2 = 1.4380e-2
// scale, i.e. a CCT of nominal · 1.4388/1.4380 (CIE 015:2018 §4.1.2 note).
double nominal_daylight_CCT(double nominal_kelvin);

}  // namespace specshade
