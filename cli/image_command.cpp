// `specshade image CUBE -o OUT.exr [--png OUT.png] [--half] [colour options]`: the colour of
// every pixel of a spectral image.
//
// CUBE is an ENVI header (FILE.hdr, or the data file beside one: spectral/io/envi_reader.hpp)
// or a spectral OpenEXR file (the Fichet et al. 2021 layout, image/exr_io.hpp). The output EXR
// holds linear RGB in --space (relative to Y = 1: the perfect diffuser under the illuminant
// has Y = 1; --space xyz gives X, Y, Z / 100 in the R, G, B channels) with the space's
// chromaticities attribute; --png adds the image as an sRGB display shows it (OpenColorIO,
// image/display.hpp), adapted (Bradford) from the illuminant's white to D65.
//
// The colours are those of `specshade colour` with the same options, by linearity: every
// method is linear in the spectrum, so `colour` run on the cube's unit spectra (band b = 1,
// others 0; ColourCalculator, double) gives a 3 × bands matrix M whose product with a pixel's
// spectrum is that pixel's colour — interpolation to the method's grid, extrapolation,
// weights, RGB matrix and chromatic adaptation folded in. Per strip, the pixels (float, as read)
// are multiplied by M in float (Eigen): a sum of `bands` float products, relative error
// ≲ bands · 2^-24 in the worst case, ~1e-7 typically, of the order of the float EXR itself.
//
// --emissive: pixels are radiances, integrated without an illuminant (an equal-energy value 1
// gives Y = 100 — the scale of `colour --emissive` before it normalises each source to its own
// Y = 100, which an image cannot do without losing its shading); the PNG is exposed so that
// the brightest pixel's Y is the display's peak, adopted white E.
//
// Memory and time: the cube is read strip by strip (~16 MB of float values at a time; ENVI),
// and each strip's RGB goes to the EXR (ExrRgbStripWriter) on a second thread, compressed
// there while the next strip is read and converted; only --png keeps a whole-image buffer
// (3 doubles a pixel, for the display transform). A spectral EXR is read whole by
// read_spectral_exr (OpenEXR decodes whole files), once.
// NaN or infinity in a pixel is refused, naming the pixel and the band.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <future>
#include <filesystem>
#include <memory>
#include <optional>
#include <vector>

#include "cli/colour_options.hpp"
#include "cli/commands.hpp"
#include "cli/output_paths.hpp"
#include "image/display.hpp"
#include "image/exr_io.hpp"
#include "image/png_io.hpp"
#include "image/spectral_image_source.hpp"
#include "spectral/ascii_case.hpp"
#include "spectral/colour/chromatic_adaptation.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade::cli {

namespace {

struct ImageCommandOptions {
  ColourOptions colour;
  std::string cube;
  std::string output;
  std::string png;
  bool half = false;
  std::string compression = "zip";
  bool quiet = false;
};

CLI::Validator image_file_named(const std::string& extension) {
  return CLI::Validator(
      [extension](std::string& path) -> std::string {
        if (std::filesystem::is_directory(path) || lower_case_extension(path) == extension) return {};
        return "expected a file name like OUT" + extension + ", got " + path;
      },
      "");
}

// The colour of each unit spectrum of the cube's bands under the settings: output = M · pixel.
struct ImageColourMatrices {
  Eigen::Matrix3Xd RGB;         // in settings.space, Y = 1 scale (what the EXR holds)
  Eigen::Matrix3Xd CIE_RGB;     // CIE 1931 RGB, E = 1 -> Y = 1 (what the display takes)
  Eigen::Vector3d white_XYZ;    // of the perfect diffuser (Y = 100), or of E for emissive
};

ImageColourMatrices image_colour_matrices(const std::vector<double>& wavelengths_nm, const SpectralDistribution& illuminant,
                                          const ColourSettings& settings, double scale) {
  const auto B = static_cast<Eigen::Index>(wavelengths_nm.size());
  std::vector<std::string> labels;
  for (Eigen::Index b = 0; b < B; ++b) labels.push_back(fmt::format("band {} ({:g} nm)", b, wavelengths_nm[static_cast<std::size_t>(b)]));
  const MultiSpectralDistributions unit(wavelengths_nm, Eigen::MatrixXd::Identity(B, B), labels, "unit spectra of the bands");
  ColourSettings linear = settings;
  linear.emissive = false;
  if (settings.emissive) linear.adaptation = ChromaticAdaptation::None;  // applied below, from the illuminant's white
  const SpectralDistribution light = settings.emissive ? specshade::illuminant("E") : illuminant;
  const ColourCalculator calculator(light, linear);
  const std::vector<SampleColour> colours = calculator.colours(unit);
  ImageColourMatrices m{Eigen::Matrix3Xd(3, B), Eigen::Matrix3Xd(3, B), calculator.white_XYZ()};
  const RGBColourSpace& cie = rgb_colour_space("cie-rgb");
  for (Eigen::Index b = 0; b < B; ++b) {
    m.RGB.col(b) = colours[static_cast<std::size_t>(b)].RGB * scale;
    m.CIE_RGB.col(b) = cie.XYZ_to_RGB * colours[static_cast<std::size_t>(b)].XYZ * (scale / 100.0);
  }
  if (settings.emissive && settings.adaptation != ChromaticAdaptation::None) {
    // As ColourCalculator does for the cie-rgb space: to XYZ, adapted from the illuminant's
    // white to the space's, back to RGB (linear, so one 3 × 3 matrix).
    const Eigen::Vector3d white = ColourCalculator(illuminant, settings).white_XYZ();
    const RGBColourSpace& space = calculator.space();
    Eigen::Matrix3d A;
    for (int k = 0; k < 3; ++k)
      A.col(k) = adapt(Eigen::Vector3d::Unit(k), white / white.y(), xy_to_XYZ(space.white_xy), settings.adaptation);
    m.RGB = space.XYZ_to_RGB * A * space.RGB_to_XYZ * m.RGB;
  }
  return m;
}

}  // namespace

Command add_image_command(CLI::App& app) {
  auto o = std::make_shared<ImageCommandOptions>();
  auto* sub = app.add_subcommand("image", "Colours of every pixel of a spectral image (ENVI cube or spectral OpenEXR)");
  sub->add_option("CUBE", o->cube,
                  "Spectral image: an ENVI header FILE.hdr (or its data file) or a spectral OpenEXR file (Fichet et al. "
                  "2021 layout)")
      ->required();
  sub->add_option("-o,--output", o->output,
                  "OUT.exr: linear RGB in --space (perfect diffuser Y = 1; --space xyz: XYZ / 100), chromaticities set")
      ->check(image_file_named(".exr"))
      ->required();
  sub->add_option("--png", o->png, "Also write the image as an sRGB display shows it")->check(image_file_named(".png"));
  sub->add_flag("--half", o->half, "Write the EXR as half floats (default: 32-bit float)");
  sub->add_option("--compression", o->compression,
                  "EXR compression, lossless: zip (OpenEXR's default), piz (smaller on smooth images) or none (fastest "
                  "to write: ZIP is most of the time of a large cube)")
      ->check(CLI::IsMember({"zip", "piz", "none"}))
      ->capture_default_str();
  sub->add_flag("-q,--quiet", o->quiet, "No progress or summary on standard error");
  add_colour_options(*sub, o->colour);
  // What the shared options mean for an image (pixels, not sample files).
  sub->remove_option(sub->get_option("--layout"));
  sub->get_option("--emissive")
      ->description("Pixels are radiances: integrate without an illuminant (an equal-energy value 1 gives Y = 100), not "
                    "normalised per pixel");
  sub->get_option("--scale")->description("Multiply every pixel value by FACTOR (after the ENVI reflectance scale factor)");
  return {sub, [o](std::ostream& out, std::ostream& err) {
            check_output_file("-o", o->output);
            if (!o->png.empty()) check_output_file("--png", o->png);
            const ColourSettings settings = colour_settings(o->colour);
            if (o->colour.illuminants.size() != 1)
              throw InvalidArgument("--illuminant: one illuminant for an image (got " +
                                    std::to_string(o->colour.illuminants.size()) + ")");
            InputDiagnostics diagnostics;
            const auto lights = load_illuminants(o->colour, diagnostics);
            print_diagnostics(err, diagnostics);
            const auto start = std::chrono::steady_clock::now();
            const std::unique_ptr<SpectralImageSource> source = open_spectral_image(o->cube);
            const std::vector<double>& wl = source->wavelengths_nm();
            const std::size_t W = source->width(), H = source->height(), B = wl.size();
            validate_image_size(static_cast<int>(std::min<std::size_t>(W, kMaxImageSide + 1)),
                                static_cast<int>(std::min<std::size_t>(H, kMaxImageSide + 1)), "spectral image");
            const ImageColourMatrices m = image_colour_matrices(wl, lights.front().sd, settings, o->colour.scale > 0 ? o->colour.scale : 1.0);
            const bool display = !o->png.empty();
            // Rows 0-2: the EXR's RGB; rows 3-5 (with --png): CIE RGB for the display.
            Eigen::MatrixXf M(display ? 6 : 3, static_cast<Eigen::Index>(B));
            M.topRows(3) = m.RGB.cast<float>();
            if (display) M.bottomRows(3) = m.CIE_RGB.cast<float>();

            const RGBColourSpace& space = rgb_colour_space(settings.space);
            ExrRgbStripWriter exr(o->output, static_cast<int>(W), static_cast<int>(H), o->half ? ExrPixelType::Half : ExrPixelType::Float,
                                  Chromaticities{space.primary_red_xy, space.primary_green_xy, space.primary_blue_xy, space.white_xy},
                                  o->compression == "none"  ? ExrCompression::None
                                  : o->compression == "piz" ? ExrCompression::Piz
                                                            : ExrCompression::Zip);
            std::vector<Eigen::Array3d> shown(display ? W * H : 0);
            const std::size_t strip_rows = rows_per_strip(*source);  // 16 MB of float
            std::vector<float> strip(strip_rows * W * B);
            Eigen::MatrixXf result(M.rows(), static_cast<Eigen::Index>(strip_rows * W));
            // Two strips of output RGB: one being written (compressed on OpenEXR's threads) while
            // the next is read and converted here.
            std::array<std::vector<float>, 2> rgb_strips;
            std::future<void> writing;
            const bool progress = !o->quiet && W * H * B > (std::size_t{16} << 20);
            int reported_tenths = 0;
            for (std::size_t y0 = 0, k = 0; y0 < H; y0 += strip_rows, ++k) {
              const std::size_t y1 = std::min(H, y0 + strip_rows), n = (y1 - y0) * W;
              const std::span<float> values(strip.data(), n * B);
              source->read_rows(y0, y1, values);
              const Eigen::Map<const Eigen::MatrixXf> S(values.data(), static_cast<Eigen::Index>(B), static_cast<Eigen::Index>(n));
              auto R = result.leftCols(static_cast<Eigen::Index>(n));
              R.noalias() = M * S;
              if (!R.allFinite())
                for (Eigen::Index i = 0; i < R.cols(); ++i)
                  if (!R.col(i).allFinite())
                    throw Error(fmt::format("{}: pixel x = {}, y = {}: its colour is not finite (values beyond the range of "
                                            "float)", o->cube, static_cast<std::size_t>(i) % W, y0 + static_cast<std::size_t>(i) / W));
              std::vector<float>& rgb = rgb_strips[k % 2];  // its last write was waited for a strip ago
              rgb.resize(n * 3);
              Eigen::Map<Eigen::Matrix3Xf>(rgb.data(), 3, static_cast<Eigen::Index>(n)) = R.topRows(3);
              if (display)
                for (std::size_t i = 0; i < n; ++i) shown[y0 * W + i] = R.col(static_cast<Eigen::Index>(i)).tail<3>().cast<double>().array();
              if (writing.valid()) writing.get();  // the previous strip, in order (rethrows its error)
              writing = std::async(std::launch::async, [&exr, &rgb, rows = static_cast<int>(y1 - y0)] { exr.write_rows(rgb, rows); });
              const int tenths = static_cast<int>(10 * y1 / H);
              if (progress && tenths > reported_tenths && y1 < H) {
                reported_tenths = tenths;
                err << "specshade image: " << 10 * tenths << " % (" << y1 << " of " << H << " lines)\n" << std::flush;
              }
            }
            writing.get();
            const double convert_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            exr.commit();
            out << o->output << "\n";
            std::size_t out_of_gamut = 0;
            if (display) {
              Eigen::Vector3d adopted_white = m.white_XYZ / 100.0;
              if (settings.emissive) {
                // Exposure: the brightest pixel at the display's peak (Y of CIE RGB is its luminance row).
                double max_Y = 0;
                const Eigen::RowVector3d Y_row = rgb_colour_space("cie-rgb").RGB_to_XYZ.row(1);
                for (const auto& c : shown) max_Y = std::max(max_Y, Y_row.dot(c.matrix()));
                if (max_Y > 0)
                  for (auto& c : shown) c /= max_Y;
                adopted_white = Eigen::Vector3d::Ones();
              }
              const DisplayedImage d = display_colorimetric(shown, static_cast<int>(W), static_cast<int>(H), "srgb",
                                                            ChromaticAdaptation::Bradford, false, adopted_white);
              write_png_rgb8(o->png, d.image, {{{"Software", "specshade"}}});
              out << o->png << "\n";
              out_of_gamut = d.out_of_gamut_pixels;
            }
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
            if (!o->quiet) {
              err << fmt::format("specshade image: {} × {} × {} bands ({:g}-{:g} nm, {}) in {:.3g} s (reading, converting "
                                 "and writing the EXR {:.3g} s, then the rest {:.3g} s)",
                                 W, H, B, wl.front(), wl.back(), source->description(), seconds, convert_seconds,
                                 seconds - convert_seconds);
              if (display) err << fmt::format("; {} pixels outside the sRGB display's gamut", out_of_gamut);
              err << "\n";
            }
          }};
}

}  // namespace specshade::cli
