#pragma once
// Reflectance values outside [0, 1]. A reflectance (or transmittance) is a fraction of the
// incident light, but measured data leave it a little: above 1 for fluorescent samples or a
// white standard darker than the sample, below 0 from noise at the ends of the range. Such
// data are used as given — the Fresnel terms clamp R₀ to [0, 1] themselves — and the user
// is warned: values far above 1 usually mean a file in percent, or an emission spectrum given
// where a reflectance was expected.

#include <string>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// Empty when every value lies in [0, 1]; otherwise what lies outside, e.g.
//   "values above 1 (max 1.234 in column 'a' at 550 nm; 2 of 24 columns)"
//   "values below 0 (min -0.0021 in column 'b' at 380 nm; 1 of 24 columns)"
// (both, joined by "; ", when both occur). NaN values are not reported (the readers reject them).
std::string reflectance_range_warning(const MultiSpectralDistributions& reflectances);
std::string reflectance_range_warning(const SpectralDistribution& reflectance);

// Whether reflectances look like percentages: the largest value is above 2 (no fraction of
// light reflected is, fluorescent samples reach ~1.5) and at most 150 (percent, fluorescence
// included). (The CGATS reader divides by 100 above 2 itself, from the file's own keywords:
// cgats_reader.hpp.)
bool looks_like_percent(const MultiSpectralDistributions& reflectances);

}  // namespace specshade
