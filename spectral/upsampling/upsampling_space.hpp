#pragma once
// The colorimetric setting in which RGB is upsampled to reflectance and measured back (the
// convention of issue 14, so that a round-trip error means one thing):
// - reflectances are evaluated every 1 nm over 360-830 nm (kUpsamplingShape);
// - XYZ = W · R with W the CIE 1931 2° functions (cmfs_XYZ) times the space's white
//   illuminant at 1 nm, scaled so that the perfect diffuser R ≡ 1 has Y = 1 (CIE 015:2018
//   eq. 7.1-7.3 as a sum, normalised to 1 instead of 100);
// - XYZ -> linear RGB by the normalised primary matrix (SMPTE RP 177) built from the space's
//   primaries and the chromaticity of that integrated white, so R ≡ 1 gives RGB (1, 1, 1)
//   exactly (the rounded published white would leave ~0.01 ΔE00 at white);
// - CIELAB relative to that integrated white.
// White illuminants: CIE D65 (illuminant("D65"), the 5 nm definition interpolated linearly to
// 1 nm) for srgb, display-p3 and rec2020. ACEScg's white (0.32168, 0.33767) is not a CIE
// standard illuminant; it was chosen as the chromaticity of CIE daylight near 6000 K (Academy
// TB-2018-001), so its spectrum here is the CIE daylight of that chromaticity
// (sd_CIE_illuminant_D_series, CIE 015:2018 eqs. 4.10-4.11, 5 nm interpolated linearly).
// The integrated whites are (0.312727, 0.329023) for D65 (3.6e-5 from the nominal
// (0.3127, 0.3290)) and (0.321661, 0.337539) for ACEScg (1.3e-4 from (0.32168, 0.33767)); the
// matrices use the integrated ones.

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/colour/colour_space.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/spectral_shape.hpp"

namespace specshade {

inline constexpr SpectralShape kUpsamplingShape{360.0, 830.0, 1.0};

struct UpsamplingSpace {
  std::string name;                                // "srgb", "display-p3", "rec2020", "acescg"
  const RGBColourSpace* rgb_space = nullptr;       // primaries (colour_space.hpp)
  SpectralDistribution white_illuminant;           // on kUpsamplingShape
  std::vector<double> wavelengths_nm;              // kUpsamplingShape's 471 nodes
  Eigen::Matrix<double, 3, Eigen::Dynamic> XYZ_weights;  // 3 x 471: XYZ = W · R, W · 1 has Y = 1
  Eigen::Vector3d white_XYZ;                       // W · 1
  Eigen::Matrix3d RGB_to_XYZ;                      // NPM of the primaries and white_XYZ
  Eigen::Matrix3d XYZ_to_RGB;

  Eigen::Vector3d XYZ_of_RGB(const Eigen::Vector3d& rgb) const { return RGB_to_XYZ * rgb; }
  // CIELAB of XYZ relative to white_XYZ.
  Eigen::Vector3d Lab_of_XYZ(const Eigen::Vector3d& XYZ) const;
  // XYZ and linear RGB of a reflectance sampled on wavelengths_nm (471 values).
  Eigen::Vector3d XYZ_of_reflectance(const Eigen::Ref<const Eigen::VectorXd>& reflectance) const;
  Eigen::Vector3d RGB_of_reflectance(const Eigen::Ref<const Eigen::VectorXd>& reflectance) const;
};

// The four spaces upsampling supports, built once (thread-safe). Throws InvalidArgument
// listing them for any other name.
const UpsamplingSpace& upsampling_space(std::string_view name);
std::vector<std::string> upsampling_space_names();

// Throws InvalidArgument "<what>: ..." unless every component of rgb is finite and in [0, 1].
void check_upsampling_rgb(const Eigen::Vector3d& rgb, std::string_view what);

// The channels `names` of a basis sampled on kUpsamplingShape, one column each (471 x
// names.size()), in the order of names: the matrix a basis method multiplies its weights by.
Eigen::MatrixXd channels_on_upsampling_shape(const MultiSpectralDistributions& basis, std::span<const char* const> names);

}  // namespace specshade
