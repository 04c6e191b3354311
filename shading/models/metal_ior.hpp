#pragma once
// Complex refractive indices n + ik of the metals shipped in data/metals/ (PAPER.md
// section 4, "Measured metals"), by name, and their normal-incidence reflectance R(λ) — the
// F(λ, 0) of the paper's assumption 3.
//
// Names are the dataset paths without "metals/" and ".csv": "Au", "Ag", "Cu", "Al", "Cr",
// "Fe", "Ti", "Ni", "Co", "Pd", "V", "Pt", "W" (the primary set), and "mcpeak2015/Au",
// "mitsuba3/Cu", "pbrt_v4/CuZn", ... (alternative measurements and renderer presets).

#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/interpolation.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

// Every valid name, sorted.
std::vector<std::string> metal_names();

// The index of one metal: channels "n" and "k" on the source's own (irregular) wavelengths,
// with the dataset's interpolation (cubic spline) and extrapolation (end values). Throws
// InvalidArgument listing the valid names for an unknown name.
MultiSpectralDistributions metal_ior(std::string_view name);
// The same data with another interpolation (e.g. Linear, as the data README's R table uses).
MultiSpectralDistributions metal_ior(std::string_view name, Interpolation interpolation);

// R0(λ) = ((n − 1)² + k²)/((n + 1)² + k²) from nk's "n" and "k" channels interpolated (with
// nk's methods) at wavelengths_nm (strictly increasing, non-empty; else InvalidArgument).
// Interpolated n or k below 0 is taken as 0 (see normal_incidence_reflectance(n, k)), so
// R0 is in [0, 1]. The result has nk's interpolation and extrapolation.
SpectralDistribution normal_incidence_reflectance(const MultiSpectralDistributions& nk,
                                                  std::span<const double> wavelengths_nm);
// R0 of a material, F(λ, 0) of assumption 3: sampled every 1 nm at the integer wavelengths
// from min(300, the data's first) to max(830, the data's last) (rounded outwards), so that on
// every grid of integer wavelengths R0(λ) equals the exact conductor term at θ = 0 — computed
// from the same interpolated n and k — to rounding, and the error of assumption 3 at normal
// incidence is 0. Between integer wavelengths (hero sampling) the cubic spline of R0 differs
// from R0 of the interpolated n, k by at most 3e-7 (Ag; tests/fresnel_test.cpp).
SpectralDistribution normal_incidence_reflectance(const MultiSpectralDistributions& nk);

}  // namespace specshade
