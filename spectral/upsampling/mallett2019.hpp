#pragma once
// Spectral upsampling of Mallett & Yuksel (2019), "Spectral Primary Decomposition for
// Rendering with sRGB Reflectance", EGSR 2019 (DL-only / industry track),
// doi:10.2312/SR.20191216: three basis reflectances B_r, B_g, B_b, each in [0, 1], summing to
// 1 at every wavelength, whose sRGB (under D65) are the primaries. A linear sRGB triple c in
// [0, 1]³ becomes the reflectance c_r B_r + c_g B_g + c_b B_b (the paper's decomposition), which is
// in [0, 1] too (a convex combination of 0 and the bases at each wavelength). White maps to
// R ≡ 1.
//
// The bases are tabulated at 5 nm over 380-780 nm (data/upsampling/mallett2019_srgb_basis.csv);
// here they are interpolated linearly to 1 nm and extended by their end values to 360-830 nm.
// Defined for sRGB only.

#include <Eigen/Core>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// The basis as tabulated: channels red, green, blue (5 nm, 380-780 nm).
const MultiSpectralDistributions& mallett2019_basis();

// c_r B_r + c_g B_g + c_b B_b at 1 nm over 360-830 nm. Throws InvalidArgument for rgb outside
// [0, 1] or non-finite.
SpectralDistribution mallett2019_spectrum(const Eigen::Vector3d& rgb);

}  // namespace specshade
