#pragma once
// A spectral image on disk read strip by strip, whatever its format: an ENVI cube
// (spectral/io/envi_reader.hpp: any interleave, data type and byte order, converted to float
// with the reflectance scale factor applied) or a spectral OpenEXR file (the Fichet et al. 2021
// layout, image/exr_io.hpp). Rows come out pixel-major: pixel (x, y) band b at
// ((y − y0) · width + x) · bands + b. Used by `specshade image`, the Python module's
// read_spectral_image and spectral_image_to_XYZ.

#include <cstddef>
#include <memory>
#include <span>
#include <string>
#include <vector>

namespace specshade {

class SpectralImageSource {
 public:
  virtual ~SpectralImageSource() = default;
  virtual std::size_t width() const = 0;
  virtual std::size_t height() const = 0;
  // Band centres in nm, strictly increasing (checked when the file is opened).
  virtual const std::vector<double>& wavelengths_nm() const = 0;
  std::size_t band_count() const { return wavelengths_nm().size(); }
  // "ENVI bsq float32, reflectance scale factor 10000", "spectral OpenEXR".
  virtual std::string description() const = 0;
  // Rows [y0, y1) into out (exactly (y1 − y0) · width · bands values). Throws Error naming
  // the file, pixel and band for a value that is NaN or infinite.
  virtual void read_rows(std::size_t y0, std::size_t y1, std::span<float> out) = 0;
};

// path: an ENVI header (.hdr), the data file of one (its header beside it: cube.hdr for
// cube.img, or cube.img.hdr) or a spectral OpenEXR file (.exr). Throws InvalidArgument for
// any other name, ParseError / Error for a file that cannot be read, has no wavelengths, or
// whose wavelengths do not increase.
std::unique_ptr<SpectralImageSource> open_spectral_image(const std::string& path);

// Rows per strip of an image of width × height pixels and `bands` values a pixel, so that a
// strip holds about max_values values (at least one row, at most the image): the unit in which
// `specshade image`, Python's spectral_image_to_XYZ and specshade.dask read and convert cubes.
// The default, 4 Mi values (16 MB of float), keeps the memory of a conversion small whatever
// the cube's size, with reads large enough to go at the disk's speed.
inline constexpr std::size_t kStripValues = std::size_t{4} << 20;
std::size_t rows_per_strip(std::size_t width, std::size_t height, std::size_t bands, std::size_t max_values = kStripValues);
std::size_t rows_per_strip(const SpectralImageSource& source, std::size_t max_values = kStripValues);

}  // namespace specshade
