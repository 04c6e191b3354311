#pragma once
// Per-pixel colour error between two renders in CIE 1931 RGB (the spectral reference and
// the RGB shortcut of the paper): each pixel goes CIE RGB -> XYZ (the CIE 1931 matrix of
// rgb_colour_space("cie-rgb")) -> CIE 1976 L*a*b* relative to a white -> CIEDE2000
// (spectral/colour/colour_difference.hpp, Sharma, Wu & Dalal 2005).
//
// The white is normally the display white: the XYZ of CIE RGB (1, 1, 1), i.e. illuminant E
// at Y = 1, (1, 1, 1) — see cie_rgb_display_white_XYZ().

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "image/image.hpp"

namespace specshade {

// XYZ of CIE RGB (1, 1, 1): (1, 1, 1), the equal-energy white at Y = 1.
inline Eigen::Vector3d cie_rgb_display_white_XYZ() { return Eigen::Vector3d::Ones(); }

// L*a*b* of a CIE 1931 RGB colour relative to white_XYZ (finite, every component > 0).
// Throws InvalidArgument for a non-finite colour or a bad white.
Eigen::Vector3d CIE_RGB_to_Lab(const Eigen::Array3d& CIE_RGB, const Eigen::Vector3d& white_XYZ);

struct DeltaEImage {
  std::vector<double> delta_E;       // ΔE00 per pixel, row-major from the top row
  std::size_t non_finite_count = 0;  // pixels with a NaN or infinite channel in either image (ΔE 0)
};

// ΔE00 between reference and test pixel by pixel (both images in linear CIE 1931 RGB, same
// size; the float pixels are widened to double). A pixel with a non-finite channel in either
// image gets ΔE 0 and is counted in non_finite_count, so the result is always finite.
// Throws InvalidArgument when the sizes differ or the white is not finite and positive.
DeltaEImage delta_E00_image(const ImageRGB& reference_CIE_RGB, const ImageRGB& test_CIE_RGB,
                            const Eigen::Vector3d& white_XYZ);

// The same with each image's CIELAB relative to its own white: the difference an observer
// adapted to each image's white sees (compare's "adapted" ΔE00; the CIELAB von Kries-type
// normalisation by the white is the adaptation).
DeltaEImage delta_E00_image(const ImageRGB& reference_CIE_RGB, const Eigen::Vector3d& reference_white_XYZ,
                            const ImageRGB& test_CIE_RGB, const Eigen::Vector3d& test_white_XYZ);

}  // namespace specshade
