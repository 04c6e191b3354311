#pragma once
// The chromaticities attribute of the EXR files specshade writes: renders are linear CIE 1931
// RGB (primaries 700 / 546.1 / 435.8 nm, white E).

#include "image/exr_io.hpp"
#include "spectral/colour/colour_space.hpp"

namespace specshade::cli {

inline Chromaticities CIE_RGB_chromaticities() {
  const RGBColourSpace& cie = rgb_colour_space("cie-rgb");
  return {cie.primary_red_xy, cie.primary_green_xy, cie.primary_blue_xy, cie.white_xy};
}

}  // namespace specshade::cli
