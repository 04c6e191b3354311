// The paper's C_s and C_0 (eq. (2)) and C̄_0 (eq. (4)), against independent computations.
#include <gtest/gtest.h>

#include "spectral/colour/colour_space.hpp"
#include "spectral/datasets.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/paper_colours.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {
namespace {

// Under the equal-energy light E the CIE 1931 RGB system gives R = G = B (equal-area
// r̄ḡb̄; the table's column sums 3.78276, 3.78202, 3.78200 at 5 nm differ in the 5th digit).
TEST(PaperColours, EqualEnergyLightIsWhiteInCIERGB) {
  const PaperColours colours(illuminant("E"));
  const Eigen::Vector3d Cs = colours.C_s_normalised();
  EXPECT_NEAR(Cs.x(), 1.0, 2e-4);
  EXPECT_NEAR(Cs.y(), 1.0, 2e-4);
  EXPECT_NEAR(Cs.z(), 1.0, 2e-4);
  // ∫ r̄ E dλ with E = 100: 100 · 5 nm · Σ r̄ = 100 · 5 · 3.78276.
  EXPECT_NEAR(colours.C_s().x(), 100.0 * 5.0 * 3.78276, 1e-9);
  // Any other light is not white: A is reddish.
  const Eigen::Vector3d A = PaperColours(illuminant("A")).C_s_normalised();
  EXPECT_GT(A.x(), 1.2 * A.z());
}

TEST(PaperColours, ObjectColourIsLinearAndThePerfectWhiteIsTheLight) {
  const auto light = illuminant("F11");
  const PaperColours colours(light);
  const auto white = SpectralDistribution::constant(1.0, {380, 780, 5});
  EXPECT_TRUE(colours.C_0(white).isApprox(colours.C_s(), 1e-14));
  const auto& chart = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  const auto red = chart.channel("red"), blue = chart.channel("blue");
  const auto sum = SpectralDistribution(red.wavelengths_nm(), [&] {
    std::vector<double> v(red.size());
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = 0.3 * red.values()[i] + 0.7 * blue.values()[i];
    return v;
  }());
  EXPECT_TRUE(colours.C_0(sum).isApprox(0.3 * colours.C_0(red) + 0.7 * colours.C_0(blue), 1e-12));
}

// C̄_0 in CIE RGB equals the RGB that `specshade colour --space cie-rgb --method integration`
// computes (relative to Y = 1), and in sRGB the route through XYZ.
TEST(PaperColours, NormalisedObjectColourMatchesTheColourCommand) {
  const auto light = illuminant("D65");
  const auto& chart = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  for (const char* space : {"cie-rgb", "srgb", "rec2020"}) {
    ColourSettings settings;
    settings.method = TristimulusMethod::Integration;
    settings.shape = {380, 780, 5};
    settings.space = space;
    const auto expected = ColourCalculator(light, settings).colours(chart);
    const PaperColours colours(light, space);
    for (std::size_t i = 0; i < chart.channel_count(); ++i)
      EXPECT_TRUE(colours.C_0_normalised(chart.channel(i)).isApprox(expected[i].RGB, 1e-12)) << space << " " << i;
  }
}

// Hand computation at 3 wavelengths: a light and a reflectance that are 0 except at 550 nm.
TEST(PaperColours, SingleWavelength) {
  std::vector<double> w{545, 550, 555}, I{0, 2, 0}, C{0, 0.5, 0};
  const PaperColours colours(SpectralDistribution(w, I, "line", Interpolation::Linear, Extrapolation::Zero), "cie-rgb",
                             {545, 555, 5});
  // r̄ḡb̄(550 nm) = (0.02830, 0.21466, -0.00060) (Broadbent 2009 table); C_s = 2 · 5 nm · c̄.
  EXPECT_NEAR(colours.C_s().y(), 2 * 5 * dataset("cmfs/cie1931_rgb_2deg.csv").distributions.channel("gbar")(550), 1e-12);
  const auto C0 = colours.C_0(SpectralDistribution(w, C, "c", Interpolation::Linear, Extrapolation::Zero));
  EXPECT_TRUE(C0.isApprox(0.5 * colours.C_s(), 1e-14));
}

}  // namespace
}  // namespace specshade
