#pragma once
// The two colours the paper reduces its spectral models to (PAPER.md §2, eq. (2)):
//   C_s = (∫ r̄ I dλ, ∫ ḡ I dλ, ∫ b̄ I dλ)        the colour of the light
//   C_0 = (∫ r̄ C I dλ, ∫ ḡ C I dλ, ∫ b̄ C I dλ)    the colour of the object under that light
// in the CIE 1931 RGB system (the r̄ḡb̄ table itself) or in any RGB space (through x̄ȳz̄ and
// the space's matrix), and the normalised C̄_0 of eq. (4).
//
// The integrals are sums on the grid times Δλ (nm), with I in its table's relative units.
// Normalised colours divide by the luminance of C_s (Y = 0.17697 R + 0.81240 G + 0.01063 B
// in CIE RGB), so the perfect white reflector under the light has Y = 1 and, under the
// equal-energy light E, C̄_0 = (1, 1, 1) to the rounding of the r̄ḡb̄ table.

#include <Eigen/Core>
#include <string>
#include <string_view>

#include "spectral/integration/tristimulus_weights.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

class PaperColours {
 public:
  // space: "cie-rgb" (integrates r̄ḡb̄) or any name of rgb_colour_space (through XYZ of the
  // CIE 1931 2° observer). Throws InvalidArgument for an unknown space or a bad shape.
  explicit PaperColours(const SpectralDistribution& light, std::string_view space = "cie-rgb",
                        const SpectralShape& shape = {380.0, 780.0, 5.0});

  const Eigen::Vector3d& C_s() const { return C_s_; }
  Eigen::Vector3d C_0(const SpectralDistribution& reflectance) const;
  // C̄_0 = C_0 / Y(C_s) (eq. (4)); C̄_s is C_s / Y(C_s).
  Eigen::Vector3d C_0_normalised(const SpectralDistribution& reflectance) const { return C_0(reflectance) / luminance_of_C_s_; }
  Eigen::Vector3d C_s_normalised() const { return C_s_ / luminance_of_C_s_; }
  double luminance_of_C_s() const { return luminance_of_C_s_; }

 private:
  // C = weights_.matrix · (reflectance on the grid): the raw weights c̄ I Δλ (k = 1),
  // expressed in the space.
  TristimulusWeights weights_;
  Eigen::Vector3d C_s_;
  double luminance_of_C_s_;
};

}  // namespace specshade
