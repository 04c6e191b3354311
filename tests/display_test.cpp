#include "image/display.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

using Pixels = std::vector<Eigen::Array3d>;

// CIE RGB of XYZ (inverse of the CIE 1931 matrix, white E).
Eigen::Array3d CIE_RGB_of_XYZ(const Eigen::Vector3d& XYZ) {
  return (rgb_colour_space("cie-rgb").XYZ_to_RGB * XYZ).array();
}

// Our double reference of the colorimetric pipeline: CIE RGB -> XYZ -> Bradford E -> D65 ->
// linear sRGB.
Eigen::Matrix3d CIE_RGB_to_linear_sRGB_Bradford() {
  const RGBColourSpace& cie = rgb_colour_space("cie-rgb");
  const RGBColourSpace& srgb = rgb_colour_space("srgb");
  const Eigen::Matrix3d adapt_E_to_D65 = chromatic_adaptation_matrix(
      Eigen::Vector3d::Ones(), srgb.RGB_to_XYZ * Eigen::Vector3d::Ones(), ChromaticAdaptation::Bradford);
  return srgb.XYZ_to_RGB * adapt_E_to_D65 * cie.RGB_to_XYZ;
}

// ---- DisplayMode ----------------------------------------------------------------------

TEST(DisplayMode, ParseAndToStringRoundTrip) {
  EXPECT_EQ(parse_display_mode("paper"), DisplayMode::Paper);
  EXPECT_EQ(parse_display_mode("colorimetric"), DisplayMode::Colorimetric);
  EXPECT_EQ(to_string(DisplayMode::Paper), "paper");
  EXPECT_EQ(to_string(DisplayMode::Colorimetric), "colorimetric");
  for (DisplayMode mode : {DisplayMode::Paper, DisplayMode::Colorimetric}) EXPECT_EQ(parse_display_mode(to_string(mode)), mode);
  EXPECT_EQ(parse_display_mode("Paper"), DisplayMode::Paper);  // names are read in any case
  try {
    parse_display_mode("srgb");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("colorimetric"), std::string::npos) << e.what();
  }
}

// ---- Paper mode -----------------------------------------------------------------------

TEST(DisplayPaper, RoundingIsHalfAwayFromZero) {
  // The convention display_paper relies on: std::round / std::lround round halves away from 0.
  EXPECT_EQ(std::lround(15.5), 16);
  EXPECT_EQ(std::lround(16.5), 17);  // not banker's rounding (which would give 16)
  EXPECT_EQ(std::lround(-15.5), -16);
}

TEST(DisplayPaper, HalfShowsAsLevel16And8Bit132) {
  const Pixels pixels = {Eigen::Array3d(0.5, 0.5, 0.5)};
  const QuantisedImage q = display_paper(pixels, 1, 1, 32);
  ASSERT_EQ(q.levels.size(), 3u);
  ASSERT_EQ(q.image.bytes().size(), 3u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(q.levels[c], 16) << "round(31 * 0.5) = round(15.5) = 16";
    EXPECT_EQ(q.image.bytes()[c], 132) << "round(16 * 255 / 31) = round(131.6) = 132";
  }
  EXPECT_EQ(q.clipped_pixels, 0u);
}

TEST(DisplayPaper, EndsAndChannelsAreIndependent) {
  const Pixels pixels = {Eigen::Array3d(1.0, 0.0, 0.25), Eigen::Array3d(0.0, 1.0, 0.75)};
  const QuantisedImage q = display_paper(pixels, 2, 1);
  EXPECT_EQ(q.image.width(), 2);
  EXPECT_EQ(q.image.height(), 1);
  const std::vector<std::uint16_t> levels = {31, 0, 8, 0, 31, 23};  // 31 * 0.25 = 7.75, 31 * 0.75 = 23.25
  const std::vector<std::uint8_t> rgb8 = {255, 0, 66, 0, 255, 189};  // 8 * 255/31 = 65.8, 23 * 255/31 = 189.2
  EXPECT_EQ(q.levels, levels);
  EXPECT_EQ(q.image.bytes(), rgb8);
  EXPECT_EQ(q.clipped_pixels, 0u);
}

TEST(DisplayPaper, OutOfRangeAndNaNClipAndCount) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  const Pixels pixels = {
      Eigen::Array3d(-0.2, 0.5, 0.5),  // negative -> 0, clipped
      Eigen::Array3d(1.3, 0.5, 0.5),   // > 1 -> 31, clipped
      Eigen::Array3d(nan, 0.5, 0.5),   // NaN -> 0, clipped
      Eigen::Array3d(0.5, inf, -inf),  // -> 31 and 0, one clipped pixel
      Eigen::Array3d(0.5, 0.5, 0.5),   // in range
      Eigen::Array3d(-0.1, 2.0, nan),  // three bad channels, still one pixel
  };
  const QuantisedImage q = display_paper(pixels, 3, 2);
  EXPECT_EQ(q.clipped_pixels, 5u);
  EXPECT_EQ(q.levels[0], 0);
  EXPECT_EQ(q.image.bytes()[0], 0);
  EXPECT_EQ(q.levels[3], 31);
  EXPECT_EQ(q.image.bytes()[3], 255);
  EXPECT_EQ(q.levels[6], 0);
  EXPECT_EQ(q.image.bytes()[6], 0);
  EXPECT_EQ(q.levels[10], 31);
  EXPECT_EQ(q.levels[11], 0);
  EXPECT_EQ(q.levels[12], 16);
  EXPECT_EQ(q.levels[15], 0);
  EXPECT_EQ(q.levels[16], 31);
  EXPECT_EQ(q.levels[17], 0);
  // The in-range channels of clipped pixels are unaffected.
  EXPECT_EQ(q.levels[1], 16);
  EXPECT_EQ(q.levels[4], 16);
}

TEST(DisplayPaper, TwoLevelsIsOneBit) {
  const Pixels pixels = {Eigen::Array3d(0.0, 0.49, 0.5), Eigen::Array3d(0.51, 1.0, 0.25)};
  const QuantisedImage q = display_paper(pixels, 1, 2, 2);
  const std::vector<std::uint16_t> levels = {0, 0, 1, 1, 1, 0};  // round(0.5) = 1
  const std::vector<std::uint8_t> rgb8 = {0, 0, 255, 255, 255, 0};
  EXPECT_EQ(q.levels, levels);
  EXPECT_EQ(q.image.bytes(), rgb8);
  EXPECT_EQ(q.clipped_pixels, 0u);
}

TEST(DisplayPaper, LevelLimitsAndSizes) {
  const Pixels one = {Eigen::Array3d(1.0, 0.5, 0.0)};
  EXPECT_THROW(display_paper(one, 1, 1, 1), InvalidArgument);
  EXPECT_THROW(display_paper(one, 1, 1, 65537), InvalidArgument);
  const QuantisedImage q = display_paper(one, 1, 1, 65536);
  EXPECT_EQ(q.levels[0], 65535);
  EXPECT_EQ(q.levels[1], 32768);  // round(32767.5)
  EXPECT_EQ(q.image.bytes()[0], 255);
  EXPECT_EQ(q.image.bytes()[1], 128);  // 32768 * 255 / 65535 = 127.5019...
  EXPECT_THROW(display_paper(one, 2, 1), InvalidArgument);
  EXPECT_THROW(display_paper(one, 0, 1), InvalidArgument);
  EXPECT_THROW(display_paper(one, 1, -1), InvalidArgument);
}

TEST(DisplayPaper, PaperFrameBuffer512x320At5Bits) {
  const int width = 512, height = 320;
  Pixels pixels(static_cast<std::size_t>(width) * height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x)
      pixels[static_cast<std::size_t>(y) * width + x] = Eigen::Array3d(x / 511.0, y / 319.0, 0.5);
  const QuantisedImage q = display_paper(pixels, width, height, 32);
  ASSERT_EQ(q.levels.size(), 3u * width * height);
  EXPECT_EQ(q.clipped_pixels, 0u);
  EXPECT_EQ(*std::max_element(q.levels.begin(), q.levels.end()), 31);
  // The ramp in x visits every one of the 32 levels.
  std::vector<bool> seen(32, false);
  for (int x = 0; x < width; ++x) seen[q.levels[3 * static_cast<std::size_t>(x)]] = true;
  EXPECT_EQ(std::count(seen.begin(), seen.end(), true), 32);
}

// ---- Colorimetric mode ----------------------------------------------------------------

TEST(DisplayColorimetric, SrgbIsAvailableAndUnknownNamesAreRejected) {
  const std::vector<std::string> names = colorimetric_display_names();
  ASSERT_FALSE(names.empty());
  EXPECT_EQ(names.front(), "srgb");
  const Pixels one = {Eigen::Array3d(0.5, 0.5, 0.5)};
  try {
    display_colorimetric(one, 1, 1, "rec2020-pq");
    FAIL() << "expected InvalidArgument";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("srgb"), std::string::npos) << e.what();
  }
  // Display P3 needs a builtin OpenColorIO 2.1 lacks: rejected there, accepted where present.
  if (std::find(names.begin(), names.end(), "display-p3") == names.end()) {
    try {
      display_colorimetric(one, 1, 1, "display-p3");
      FAIL() << "expected InvalidArgument";
    } catch (const InvalidArgument& e) {
      EXPECT_NE(std::string(e.what()).find("DisplayP3"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("available displays: srgb"), std::string::npos) << e.what();
    }
  } else {
    EXPECT_NO_THROW(display_colorimetric(one, 1, 1, "display-p3"));
  }
  EXPECT_THROW(display_colorimetric(one, 1, 2), InvalidArgument);
}

TEST(DisplayColorimetric, WhiteEWithBradfordShowsWhite) {
  const Pixels pixels = {Eigen::Array3d(1.0, 1.0, 1.0)};
  const DisplayedImage d = display_colorimetric(pixels, 1, 1, "srgb", ChromaticAdaptation::Bradford, true);
  const std::vector<std::uint8_t> white = {255, 255, 255};
  EXPECT_EQ(d.image.bytes(), white);
  EXPECT_EQ(d.out_of_gamut_pixels, 0u);
  EXPECT_EQ(d.max_gamut_excess, 0.0);
  ASSERT_EQ(d.display_linear.size(), 3u);
  ASSERT_EQ(d.display_encoded.size(), 3u);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(d.display_linear[c], 1.0, 1e-6);
    EXPECT_NEAR(d.display_encoded[c], 1.0, 1e-5);
  }
}

TEST(DisplayColorimetric, WhiteEWithoutAdaptationIsWarm) {
  // E (x = y = 1/3) is redder and less blue than D65: without adaptation it is not white.
  const Pixels pixels = {Eigen::Array3d(0.5, 0.5, 0.5)};
  const DisplayedImage none = display_colorimetric(pixels, 1, 1, "srgb", ChromaticAdaptation::None);
  const DisplayedImage bradford = display_colorimetric(pixels, 1, 1, "srgb", ChromaticAdaptation::Bradford);
  EXPECT_GT(none.image.bytes()[0], none.image.bytes()[2] + 10);
  EXPECT_EQ(bradford.image.bytes()[0], bradford.image.bytes()[2]);
}

TEST(DisplayColorimetric, D65WhiteWithoutAdaptationShowsWhite) {
  // ASTM E308 D65 white, in CIE RGB; no adaptation needed since it already is the display white.
  const Pixels pixels = {CIE_RGB_of_XYZ(Eigen::Vector3d(0.95047, 1.0, 1.08883))};
  const DisplayedImage d = display_colorimetric(pixels, 1, 1, "srgb", ChromaticAdaptation::None);
  const std::vector<std::uint8_t> white = {255, 255, 255};
  EXPECT_EQ(d.image.bytes(), white);
  // The tabulated D65 differs from the sRGB white (0.3127, 0.3290) in the 4th decimal, so it
  // may poke out of the RGB cube by a little, never by much.
  EXPECT_LT(d.max_gamut_excess, 1e-3);
}

TEST(DisplayColorimetric, EighteenPercentGrey) {
  const int expected = static_cast<int>(std::lround(255.0 * srgb_encode(0.18)));
  EXPECT_EQ(expected, 118);  // 255 * 0.46135 = 117.6
  const Pixels pixels = {Eigen::Array3d(0.18, 0.18, 0.18)};
  const DisplayedImage d = display_colorimetric(pixels, 1, 1);
  for (int c = 0; c < 3; ++c) EXPECT_LE(std::abs(int{d.image.bytes()[c]} - expected), 1) << "channel " << c;
  EXPECT_EQ(d.out_of_gamut_pixels, 0u);
}

// OpenColorIO's sRGB curve (ExponentWithLinear gamma 2.4, offset 0.055, inverse) in double:
// the continuous form, whose linear segment meets the power segment at encoded
// 0.055 / 1.4 = 0.039286 (linear 0.0030399, slope 12.923) instead of IEC 61966-2-1's
// 0.0031308 and 12.92.
double ocio_srgb_encode(double linear) {
  const double encoded_break = 0.055 / 1.4;
  const double linear_break = std::pow((encoded_break + 0.055) / 1.055, 2.4);
  if (linear <= linear_break) return linear * encoded_break / linear_break;
  return 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
}

TEST(DisplayColorimetric, OcioFloatMatchesDoubleReference) {
  // In-gamut colours built in linear sRGB: a 17^3 lattice and a fine ramp through the sRGB
  // toe, mapped back to CIE RGB with the inverse of our double pipeline.
  std::vector<Eigen::Vector3d> linear;
  for (int r = 0; r <= 16; ++r)
    for (int g = 0; g <= 16; ++g)
      for (int b = 0; b <= 16; ++b) linear.emplace_back(r / 16.0, g / 16.0, b / 16.0);
  for (int i = 0; i <= 1000; ++i) {
    const double v = 0.01 * i / 1000.0;
    linear.emplace_back(v, 0.5 * v, 1.0 - v);
  }
  const Eigen::Matrix3d to_linear = CIE_RGB_to_linear_sRGB_Bradford();
  const Eigen::Matrix3d from_linear = to_linear.inverse();
  Pixels pixels;
  for (const Eigen::Vector3d& l : linear) pixels.push_back((from_linear * l).array());

  const int width = static_cast<int>(pixels.size());
  const DisplayedImage d = display_colorimetric(pixels, width, 1, "srgb", ChromaticAdaptation::Bradford, true);
  EXPECT_EQ(d.out_of_gamut_pixels, 0u);
  ASSERT_EQ(d.display_encoded.size(), 3 * pixels.size());

  double float_error = 0.0;      // OCIO (float) vs OCIO's own curve in double
  double float_error_power = 0.0;  // the same above IEC's break 0.0031308 (power segment)
  double iec_difference = 0.0;   // OCIO (float) vs our IEC 61966-2-1 srgb_encode in double
  double curve_difference = 0.0; // the two curves in double: definition, not arithmetic
  int max_8bit_difference = 0;
  for (std::size_t p = 0; p < pixels.size(); ++p) {
    const Eigen::Vector3d l = to_linear * pixels[p].matrix();
    for (int c = 0; c < 3; ++c) {
      const double ocio = static_cast<double>(d.display_encoded[3 * p + c]);
      const double iec = srgb_encode(l[c]);
      float_error = std::max(float_error, std::abs(ocio - ocio_srgb_encode(l[c])));
      if (l[c] > 0.0031308) float_error_power = std::max(float_error_power, std::abs(ocio - ocio_srgb_encode(l[c])));
      iec_difference = std::max(iec_difference, std::abs(ocio - iec));
      curve_difference = std::max(curve_difference, std::abs(ocio_srgb_encode(l[c]) - iec));
      const int iec8 = static_cast<int>(std::lround(255.0 * std::clamp(iec, 0.0, 1.0)));
      max_8bit_difference = std::max(max_8bit_difference, std::abs(int{d.image.bytes()[3 * p + c]} - iec8));
      EXPECT_NEAR(d.display_linear[3 * p + c], l[c], 1e-6);
    }
  }
  std::printf("[ display  ] %zu in-gamut colours: OCIO float error %.3g (%.3g on the power segment); "
              "OCIO vs IEC srgb_encode %.3g, of which %.3g is OCIO's continuous toe; max 8-bit difference %d\n",
              pixels.size(), float_error, float_error_power, iec_difference, curve_difference, max_8bit_difference);
  // Float arithmetic: largest for a channel at 0 of a bright colour, where rounding XYZ to
  // float leaves ~1.5e-7 in linear, times the toe's slope 12.9; still < 1e-3 of an 8-bit step.
  EXPECT_LT(float_error, 5e-6);
  EXPECT_LT(float_error_power, 1e-6);
  EXPECT_GT(curve_difference, 9e-6);  // the ramp does reach the break, where the curves differ most
  EXPECT_LT(curve_difference, 1e-5);
  EXPECT_LE(iec_difference, curve_difference + float_error);
  EXPECT_LE(max_8bit_difference, 1);
}

TEST(DisplayColorimetric, SpectralLocusAt500nmIsOutOfGamut) {
  const MultiSpectralDistributions& cmfs = cmfs_CIE1931_RGB();
  const std::vector<double>& wavelengths = cmfs.wavelengths_nm();
  const auto it = std::find(wavelengths.begin(), wavelengths.end(), 500.0);
  ASSERT_NE(it, wavelengths.end());
  const Eigen::Index row = it - wavelengths.begin();
  Eigen::Array3d line = cmfs.values().row(row).transpose().array();
  ASSERT_LT(line[0], 0.0) << "the 500 nm line needs negative red in CIE RGB";
  line *= 0.3 / (0.17697 * line[0] + 0.81240 * line[1] + 0.01063 * line[2]);  // Y = 0.3

  const Pixels pixels = {line, Eigen::Array3d(0.2, 0.2, 0.2), Eigen::Array3d(std::nan(""), 0.0, 0.0)};
  const DisplayedImage d = display_colorimetric(pixels, 3, 1);
  EXPECT_EQ(d.out_of_gamut_pixels, 2u);  // the line and the NaN pixel
  EXPECT_GT(d.max_gamut_excess, 0.1);
  const Eigen::Vector3d l = CIE_RGB_to_linear_sRGB_Bradford() * line.matrix();
  EXPECT_NEAR(d.max_gamut_excess, std::max({-l.minCoeff(), l.maxCoeff() - 1.0}), 1e-12);
  EXPECT_EQ(d.image.bytes()[0], 0) << "negative red clips to 0";
  for (int c = 6; c < 9; ++c) EXPECT_EQ(d.image.bytes()[c], 0) << "NaN shows black";
}

}  // namespace
}  // namespace specshade
