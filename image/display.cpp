#include "image/display.hpp"

#include <OpenColorIO/OpenColorIO.h>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "spectral/colour/colour_space.hpp"
#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"

namespace OCIO = OCIO_NAMESPACE;

namespace specshade {
namespace {

// Display-linear components this far outside [0, 1] are rounding, not out of gamut (white E
// adapted to D65 lands on 1 ± 1e-15; an 8-bit step is 4e-3).
constexpr double kGamutTolerance = 1e-6;

// XYZ handed to OpenColorIO is limited to this magnitude so that the float conversion is
// defined and OCIO's matrix cannot overflow to inf − inf (such pixels are out of gamut anyway).
constexpr double kMaxFloatXYZ = 1e30;

struct DisplayEntry {
  const char* name;
  const char* builtin;       // OpenColorIO BuiltinTransform style
  const char* linear_space;  // our rgb_colour_space with the same primaries and white
};

// OpenColorIO 2.1.2 lists "DISPLAY - CIE-XYZ-D65_to_sRGB" (matrix to Rec.709 primaries, then
// the inverse of ExponentWithLinear gamma 2.4, offset 0.055) but no Display P3 builtin;
// display-p3 is accepted only if the linked library has one under the name below.
constexpr DisplayEntry kDisplays[] = {
    {"srgb", "DISPLAY - CIE-XYZ-D65_to_sRGB", "srgb"},
    {"display-p3", "DISPLAY - CIE-XYZ-D65_to_DisplayP3", "display-p3"},
};

bool has_builtin(const char* style) {
  const OCIO::ConstBuiltinTransformRegistryRcPtr registry = OCIO::BuiltinTransformRegistry::Get();
  for (std::size_t i = 0; i < registry->getNumBuiltins(); ++i)
    if (std::strcmp(registry->getBuiltinStyle(i), style) == 0) return true;
  return false;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& name : names) out += (out.empty() ? "" : ", ") + name;
  return out;
}

const DisplayEntry& find_display(std::string_view display) {
  for (const DisplayEntry& entry : kDisplays) {
    if (display != entry.name) continue;
    if (has_builtin(entry.builtin)) return entry;
    throw InvalidArgument("display_colorimetric: display \"" + std::string(display) + "\" needs the OpenColorIO builtin \"" +
                          entry.builtin + "\", which OpenColorIO " + OCIO::GetVersion() +
                          " does not provide; available displays: " + joined(colorimetric_display_names()));
  }
  throw InvalidArgument("display_colorimetric: unknown display \"" + std::string(display) +
                        "\"; available displays: " + joined(colorimetric_display_names()));
}

// Checks the image size against the buffer; returns width * height.
std::size_t pixel_count(std::size_t buffer_pixels, int width, int height, const char* what) {
  if (width < 1 || height < 1)
    throw InvalidArgument(std::string(what) + ": image size " + std::to_string(width) + " x " +
                          std::to_string(height) + " is not at least 1 x 1");
  const std::size_t count = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (buffer_pixels != count)
    throw InvalidArgument(std::string(what) + ": " + std::to_string(buffer_pixels) + " pixels given for a " +
                          std::to_string(width) + " x " + std::to_string(height) + " image (" +
                          std::to_string(count) + " expected)");
  return count;
}

}  // namespace

namespace {

constexpr std::array kDisplayModeNames{EnumName<DisplayMode>{DisplayMode::Paper, "paper"},
                                       EnumName<DisplayMode>{DisplayMode::Colorimetric, "colorimetric"}};

}  // namespace

DisplayMode parse_display_mode(std::string_view name) { return parse_enum(name, kDisplayModeNames, "display mode"); }

std::string to_string(DisplayMode mode) { return enum_name(mode, kDisplayModeNames); }

QuantisedImage display_paper(std::span<const Eigen::Array3d> normalised_CIE_RGB, int width, int height, int levels) {
  if (levels < 2 || levels > 65536)
    throw InvalidArgument("display_paper: levels " + std::to_string(levels) + " is not in 2..65536");
  const std::size_t count = pixel_count(normalised_CIE_RGB.size(), width, height, "display_paper");
  const long top = levels - 1;

  QuantisedImage out{Image8(width, height), std::vector<std::uint16_t>(3 * count), 0};
  std::uint8_t* bytes = out.image.data();
  for (std::size_t p = 0; p < count; ++p) {
    bool clipped = false;
    for (int c = 0; c < 3; ++c) {
      double v = normalised_CIE_RGB[p][c];
      if (std::isnan(v) || v < 0.0) {
        v = 0.0;
        clipped = true;
      } else if (v > 1.0) {
        v = 1.0;
        clipped = true;
      }
      // PAPER.md §2: round((N − 1) · C̄); clamping first gives the same level and keeps it in range.
      const long level = std::lround(static_cast<double>(top) * v);
      const std::size_t i = 3 * p + static_cast<std::size_t>(c);
      out.levels[i] = static_cast<std::uint16_t>(level);
      // round(level · 255 / (N − 1)) in exact integers, halves up: the device's levels rescaled
      // to bytes exactly, where quantise_8bit(level / (N − 1)) could round a half the other way.
      bytes[i] = static_cast<std::uint8_t>((level * 510 + top) / (2 * top));
    }
    if (clipped) ++out.clipped_pixels;
  }
  return out;
}

std::vector<std::string> colorimetric_display_names() {
  std::vector<std::string> names;
  for (const DisplayEntry& entry : kDisplays)
    if (has_builtin(entry.builtin)) names.emplace_back(entry.name);
  return names;
}

DisplayedImage display_colorimetric(std::span<const Eigen::Array3d> CIE_RGB, int width, int height,
                                    std::string_view display, ChromaticAdaptation adaptation, bool keep_float,
                                    const Eigen::Vector3d& adopted_white_XYZ) {
  const std::size_t count = pixel_count(CIE_RGB.size(), width, height, "display_colorimetric");
  const DisplayEntry& entry = find_display(display);
  const RGBColourSpace& cie = rgb_colour_space("cie-rgb");
  const RGBColourSpace& space = rgb_colour_space(entry.linear_space);
  if (!adopted_white_XYZ.allFinite() || !(adopted_white_XYZ.y() > 0.0))
    throw InvalidArgument("display_colorimetric: the adopted white must be a finite XYZ with Y > 0");

  // CIE RGB -> XYZ -> adapted from the adopted white (at Y = 1) to the display white, which is
  // the display's RGB (1, 1, 1) (D65 (0.3127, 0.3290), as OCIO's builtins use).
  const Eigen::Vector3d adopted = adopted_white_XYZ / adopted_white_XYZ.y();
  const Eigen::Vector3d white_display = space.RGB_to_XYZ * Eigen::Vector3d::Ones();
  const Eigen::Matrix3d CIE_RGB_to_XYZ = chromatic_adaptation_matrix(adopted, white_display, adaptation) * cie.RGB_to_XYZ;

  DisplayedImage out{Image8(width, height), {}, {}, 0, 0.0};
  std::vector<float> buffer(3 * count);  // XYZ in, display encoding out (OCIO works in place)
  if (keep_float) out.display_linear.resize(3 * count);
  for (std::size_t p = 0; p < count; ++p) {
    const Eigen::Vector3d rgb = CIE_RGB[p].matrix();
    Eigen::Vector3d XYZ = Eigen::Vector3d::Zero();
    if (rgb.allFinite()) {
      XYZ = CIE_RGB_to_XYZ * rgb;
      const Eigen::Vector3d linear = space.XYZ_to_RGB * XYZ;
      const double excess = std::max({0.0, -linear.minCoeff(), linear.maxCoeff() - 1.0});
      if (excess > kGamutTolerance) {
        ++out.out_of_gamut_pixels;
        out.max_gamut_excess = std::max(out.max_gamut_excess, excess);
      }
      if (keep_float)
        for (int c = 0; c < 3; ++c) out.display_linear[3 * p + static_cast<std::size_t>(c)] = static_cast<float>(linear[c]);
    } else {
      // XYZ 0: shown black; counted out of gamut, max_gamut_excess unchanged.
      ++out.out_of_gamut_pixels;
    }
    for (int c = 0; c < 3; ++c)
      buffer[3 * p + static_cast<std::size_t>(c)] = static_cast<float>(std::clamp(XYZ[c], -kMaxFloatXYZ, kMaxFloatXYZ));
  }

  // One processor for the whole image. Lossless optimisation: OCIO's default (VERY_GOOD)
  // would allow its fast approximate pow. (The OCIO_OPTIMIZATION_FLAGS environment variable
  // can still override this.)
  try {
    const OCIO::BuiltinTransformRcPtr transform = OCIO::BuiltinTransform::Create();
    transform->setStyle(entry.builtin);
    transform->setDirection(OCIO::TRANSFORM_DIR_FORWARD);
    const OCIO::ConstConfigRcPtr config = OCIO::Config::CreateRaw();
    const OCIO::ConstProcessorRcPtr processor = config->getProcessor(transform);
    const OCIO::ConstCPUProcessorRcPtr cpu =
        processor->getOptimizedCPUProcessor(OCIO::BIT_DEPTH_F32, OCIO::BIT_DEPTH_F32, OCIO::OPTIMIZATION_LOSSLESS);
    OCIO::PackedImageDesc image(buffer.data(), static_cast<long>(width), static_cast<long>(height), 3);
    cpu->apply(image);
  } catch (const OCIO::Exception& e) {
    throw Error(std::string("display_colorimetric: OpenColorIO \"") + entry.builtin + "\": " + e.what());
  }

  std::uint8_t* bytes = out.image.data();
  for (std::size_t i = 0; i < 3 * count; ++i) bytes[i] = quantise_8bit(buffer[i]);
  if (keep_float) out.display_encoded = std::move(buffer);
  return out;
}

}  // namespace specshade
