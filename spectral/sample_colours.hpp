#pragma once
// Colours of measured spectra: the computation behind `specshade colour`. For each sample,
// XYZ (perfect diffuser Y = 100), chromaticity xy, CIE 1976 L*a*b* and linear RGB in a
// chosen space (relative to Y = 1), with samples outside the RGB gamut flagged.
//
// The "cie-rgb" space integrates against the CIE 1931 r̄ḡb̄ table itself, as the paper does;
// every other space goes through XYZ and the space's matrix.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/spectral_distribution.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {

struct ColourSettings {
  Observer observer = Observer::CIE1931_2deg;
  TristimulusMethod method = TristimulusMethod::ASTME308;
  SpectralShape shape{360.0, 780.0, 5.0};
  std::string space = "srgb";
  // Adaptation from the illuminant's white to the space's white; None keeps the colour of
  // the light in the RGB values (the paper's situation).
  ChromaticAdaptation adaptation = ChromaticAdaptation::None;
  // Samples are light sources: each is normalised to its own Y = 100, and L*a*b* is relative
  // to the illuminant's white.
  bool emissive = false;
};

struct SampleColour {
  std::string sample;
  Eigen::Vector3d XYZ;  // Y = 100 for the perfect reflecting diffuser (or the source itself)
  Eigen::Vector2d xy;
  Eigen::Vector3d Lab;
  Eigen::Vector3d RGB;     // linear, in settings.space, relative to Y = 1
  bool out_of_gamut;       // some RGB component < 0 or > 1 (not clipped)
};

// Holds the weights of one (illuminant, settings); build once, convert many samples.
class ColourCalculator {
 public:
  // Throws InvalidArgument for an unknown space, an unsupported method/interval, or
  // "cie-rgb" with an observer other than CIE 1931 2°.
  ColourCalculator(const SpectralDistribution& illuminant, ColourSettings settings);

  std::vector<SampleColour> colours(const MultiSpectralDistributions& samples) const;

  const ColourSettings& settings() const { return settings_; }
  const Eigen::Vector3d& white_XYZ() const { return white_XYZ_; }  // the perfect diffuser
  const RGBColourSpace& space() const { return *space_; }

 private:
  ColourSettings settings_;
  const RGBColourSpace* space_;
  TristimulusWeights XYZ_weights_;                     // of the samples (no illuminant if emissive)
  std::optional<TristimulusWeights> CIE_RGB_weights_;  // for "cie-rgb": r̄ḡb̄ weights
  Eigen::Vector3d white_XYZ_;
};

// Luminance row of the CIE 1931 RGB system: Y = 0.17697 R + 0.81240 G + 0.01063 B (CIE 1931;
// the middle row of the CIE RGB -> XYZ matrix). With it the r̄ḡb̄ weights give RGB with
// Y = 1 for the perfect diffuser, the scale of the cie-rgb space.
Eigen::RowVector3d CIE1931_RGB_luminance();

}  // namespace specshade
