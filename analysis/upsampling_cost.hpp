#pragma once
// What an RGB asset costs when the light changes: each measured reflectance of a set is
// reduced to its linear sRGB under D65 (the colour an RGB texture or colour picker holds),
// upsampled back to a spectrum by a method of spectral/upsampling/upsampling.hpp, and the two
// spectra are compared under other lights: ΔE00 between the measured sample and its
// upsampled stand-in, CIELAB relative to each light's perfect diffuser.
//
// Convention (spectral/upsampling/upsampling_space.hpp): 360-830 nm at 1 nm, CIE 1931 2°,
// the measured spectra resampled by their own interpolation (constant beyond their range);
// sRGB from the D65-integrated white. Colours outside the sRGB cube (negative or above 1,
// e.g. the ColorChecker's cyan) are clipped to it before upsampling and counted: for them
// even the D65 row is not zero.
//
// Lights: D65 (the light the RGB was taken under: the round-trip floor), A, D50, F2, F11, the
// nine CIE 015:2018 LEDs, and a narrow-band RGB LED (three Gaussian lines, 455, 530 and
// 625 nm, 20 nm FWHM, equal peaks) where metamerism is largest.

#include <string>
#include <vector>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

struct UpsamplingCostRow {
  std::string set;         // "colorchecker", "colorchecker-ohta", "cri-tcs", "cie224-ces"
  std::string method;      // "jakob2019", "mallett2019", "smits1999"
  std::string illuminant;  // its name
  std::size_t samples = 0;
  std::size_t clipped = 0;  // samples whose sRGB left [0, 1] and was clipped
  double dE00_mean = 0, dE00_p95 = 0, dE00_max = 0;
};

// The lights above, by name (the narrow-band LED is "RGB-LED-narrow").
std::vector<std::string> upsampling_cost_illuminant_names();

// The narrow-band RGB LED of the header, on 360-830 nm at 1 nm.
SpectralDistribution narrow_band_rgb_led();

// Rows for every set, method and light, in that nesting order.
std::vector<UpsamplingCostRow> upsampling_cost(
    const std::vector<std::string>& sets = {"colorchecker", "colorchecker-ohta", "cri-tcs", "cie224-ces"});

// CSV: set,method,illuminant,samples,clipped,dE00_mean,dE00_p95,dE00_max.
std::string to_csv(const std::vector<UpsamplingCostRow>& rows);

}  // namespace specshade
