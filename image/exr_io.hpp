#pragma once
// OpenEXR input and output (OpenEXR 3.1 behind this header; callers see Eigen only).
//
// - RGB images: channels R, G, B (OpenEXR Technical Introduction, "RGB Color"), HALF or FLOAT,
//   lossless ZIP compression, and the standard `chromaticities` attribute giving the CIE 1931
//   xy of the primaries and the white the values are relative to.
// - Spectral images in the layout of Fichet, Pacanowski & Wilkie, "An OpenEXR Layout for
//   Spectral Images", JCGT 10(3), 2021: one channel per band named
//   `S0.<wavelength>nm` (S0 the first Stokes component, i.e. unpolarised emissive), the
//   wavelength written with a decimal comma because '.' separates OpenEXR layers — exactly as
//   their reference code (spectral-exr) spells it: fixed notation, six decimals, e.g.
//   `S0.550,000000nm`; the string attributes spectralLayoutVersion = "1.0" and
//   emissiveUnits = "W.m^-2.sr^-1"; optionally R, G, B channels holding an RGB preview, which
//   the layout recommends so that ordinary viewers show something.
//
// Every writer goes through a temporary file beside the target, renamed over it when complete
// (image/atomic_write.hpp): an exception leaves an earlier file intact and no temporary
// behind. Errors throw specshade::Error (InvalidArgument for bad arguments) naming the path.

#include <Eigen/Core>
#include <optional>
#include <memory>
#include <span>
#include <string>
#include <string_view>

#include "image/image.hpp"

namespace specshade {

enum class ExrPixelType {
  Half,   // 16-bit IEEE 754 binary16: 11 significant bits, relative error <= 2^-11; finite
          // values beyond ±65504 are clamped to ±65504 (infinities and NaN are kept)
  Float,  // 32-bit float: exactly the values of ImageRGB / SpectralImage
};

// Lossless compression of an EXR written strip by strip. ZIP (zlib on blocks of 16 scan lines,
// OpenEXR's default level) is what every other writer here uses and every reader takes; PIZ
// (wavelet + Huffman) is smaller on smooth images; none writes the floats as they are, 12 MB
// for a 1024 x 1024 float RGB image, about 10x faster than ZIP.
enum class ExrCompression { Zip, Piz, None };

// CIE 1931 xy chromaticities of the RGB primaries and of the white (OpenEXR's
// `chromaticities` attribute). The file stores them as float.
struct Chromaticities {
  Eigen::Vector2d red_xy;
  Eigen::Vector2d green_xy;
  Eigen::Vector2d blue_xy;
  Eigen::Vector2d white_xy;

  // ITU-R BT.709 primaries with D65 white (0.3127, 0.3290): the sRGB/Rec.709 space and the
  // value OpenEXR assumes when a file has no chromaticities attribute.
  static Chromaticities rec709();

  bool operator==(const Chromaticities&) const = default;
};

struct ExrRgbImage {
  ImageRGB image;
  Chromaticities chromaticities;    // from the file, or Chromaticities::rec709() if absent
  bool has_chromaticities = false;  // whether the file carries the attribute
};

// Writes an RGB OpenEXR file. Throws InvalidArgument for non-finite chromaticities, Error
// naming the path when the file cannot be written.
void write_exr_rgb(const std::string& path, const ImageRGB& image, ExrPixelType pixel_type,
                   const Chromaticities& chromaticities);

// An RGB OpenEXR file (ZIP, as write_exr_rgb) written a strip of rows at a time, top row
// first, for images made strip by strip (`specshade image`): the whole image is never held,
// and a strip is compressed (on OpenEXR's thread pool) while the caller, on another thread,
// makes the next one. The file appears at path only on commit(), through AtomicFileWriter;
// a writer destroyed before that leaves nothing behind. Calls must not overlap.
class ExrRgbStripWriter {
 public:
  ExrRgbStripWriter(const std::string& path, int width, int height, ExrPixelType pixel_type,
                    const Chromaticities& chromaticities, ExrCompression compression = ExrCompression::Zip);
  ~ExrRgbStripWriter();
  ExrRgbStripWriter(const ExrRgbStripWriter&) = delete;
  ExrRgbStripWriter& operator=(const ExrRgbStripWriter&) = delete;

  // The next `rows` rows: rows × width pixels of interleaved R, G, B. Throws InvalidArgument
  // for a size that does not fit, Error naming the path when writing fails.
  void write_rows(std::span<const float> rgb, int rows);
  int rows_written() const;
  // Throws Error unless every row was written; then flushes and renames into place.
  void commit();

 private:
  struct File;
  std::unique_ptr<File> file_;
};

// Writes a one-channel 32-bit float OpenEXR file of values (width × height, row-major from
// the top row; e.g. a ΔE00 map): channel "Y", which viewers show as grey, and the string
// attribute "quantity" naming what the values are. Throws InvalidArgument for a size that
// does not match, Error naming the path when the file cannot be written.
void write_exr_scalar(const std::string& path, std::span<const float> values, int width, int height,
                      const std::string& quantity);

// Reads the R, G and B channels of an OpenEXR file (any pixel type; its data window).
// Throws Error naming the path if the file is missing, not OpenEXR, or lacks R, G or B;
// ParseError naming the path, before anything is allocated, when its header does not agree
// with the file or exceeds the read budget (image/exr_header_check.hpp).
ExrRgbImage read_exr_rgb(const std::string& path);

// ---- Spectral layout (Fichet et al. 2021) ----

inline constexpr std::string_view kSpectralLayoutVersion = "1.0";
inline constexpr std::string_view kEmissiveUnits = "W.m^-2.sr^-1";

// The channel name of an emissive band: "S0." + wavelength in fixed notation with six
// decimals and a decimal comma + "nm", e.g. 550 -> "S0.550,000000nm". Throws InvalidArgument
// for a non-positive or non-finite wavelength.
std::string spectral_exr_channel_name(double wavelength_nm);

// The wavelength in nm of an emissive spectral channel name `S0.<value>[prefix](m|Hz)`:
// value with a decimal comma (the layout) or point (accepted too) and an optional exponent,
// an optional SI prefix (Y Z E P T G M k h da d c m u n p) and the unit m or Hz (converted by
// λ = c / f). std::nullopt for any other name (R, G, S1.550nm, T.550nm, ...).
std::optional<double> parse_spectral_exr_channel_name(std::string_view name);

// Writes the spectral image as S0.* channels (FLOAT by default) with the layout's attributes.
// The second form adds an RGB preview (same size) in R, G, B with its chromaticities.
// Throws InvalidArgument when two wavelengths give the same channel name (they differ by
// less than 1e-6 nm) or the preview's size differs, Error naming the path on I/O failure.
void write_spectral_exr(const std::string& path, const SpectralImage& image,
                        ExrPixelType pixel_type = ExrPixelType::Float);
void write_spectral_exr(const std::string& path, const SpectralImage& image, const ImageRGB& rgb_preview,
                        const Chromaticities& preview_chromaticities, ExrPixelType pixel_type = ExrPixelType::Float);

// Reads the S0.* channels of a spectral OpenEXR file, bands sorted by wavelength (the names
// carry six decimals, so a wavelength reads back within 5e-7 nm of what was written).
// Throws Error naming the path for a file that is missing, not OpenEXR, or not spectral (no
// S0 channels; a reflective file, with T.* channels only, is named as such), ParseError as
// read_exr_rgb for a header that disagrees with the file or exceeds the read budget.
// Polarised files read as their S0 (total intensity) bands; S1..S3 are ignored.
SpectralImage read_spectral_exr(const std::string& path);

}  // namespace specshade
