#include "image/spectral_image_source.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "image/exr_io.hpp"
#include "image/image.hpp"
#include "spectral/ascii_case.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/envi_reader.hpp"

namespace specshade {

namespace {

void check_increasing(const std::vector<double>& wavelengths_nm, const std::string& path) {
  for (std::size_t b = 1; b < wavelengths_nm.size(); ++b)
    if (!(wavelengths_nm[b] > wavelengths_nm[b - 1]))
      throw InvalidArgument(fmt::format("{}: wavelengths must increase; band {} is {:g} nm after {:g} nm", path, b,
                                        wavelengths_nm[b], wavelengths_nm[b - 1]));
}

class EnviSource final : public SpectralImageSource {
 public:
  explicit EnviSource(const std::string& header) : reader_(header) {
    if (reader_.header().wavelength_nm.empty())
      throw ParseError(header, 0, "no 'wavelength = { ... }' list: the bands' wavelengths are needed to compute colours");
    check_increasing(reader_.header().wavelength_nm, header);
  }
  std::size_t width() const override { return reader_.width(); }
  std::size_t height() const override { return reader_.height(); }
  const std::vector<double>& wavelengths_nm() const override { return reader_.header().wavelength_nm; }
  std::string description() const override {
    const EnviHeader& h = reader_.header();
    return fmt::format("ENVI {} {}{}", to_string(h.interleave), to_string(h.data_type),
                       h.reflectance_scale_factor ? fmt::format(", reflectance scale factor {:g}", *h.reflectance_scale_factor)
                                                  : std::string());
  }
  void read_rows(std::size_t y0, std::size_t y1, std::span<float> out) override { reader_.read_rows(y0, y1, out); }

 private:
  EnviReader reader_;
};

// OpenEXR decodes whole files: the image is read once, whole, and handed out by rows.
class SpectralExrSource final : public SpectralImageSource {
 public:
  explicit SpectralExrSource(const std::string& path) : path_(path), image_(read_spectral_exr(path)) {
    check_increasing(image_.wavelengths_nm(), path);
  }
  std::size_t width() const override { return static_cast<std::size_t>(image_.width()); }
  std::size_t height() const override { return static_cast<std::size_t>(image_.height()); }
  const std::vector<double>& wavelengths_nm() const override { return image_.wavelengths_nm(); }
  std::string description() const override { return "spectral OpenEXR"; }
  void read_rows(std::size_t y0, std::size_t y1, std::span<float> out) override {
    const std::size_t B = image_.band_count(), W = width();
    if (y1 > height() || y0 > y1 || out.size() != (y1 - y0) * W * B)
      throw InvalidArgument(fmt::format("{}: rows {} to {} of {} into {} values", path_, y0, y1, height(), out.size()));
    const float* from = image_.data() + y0 * W * B;
    for (std::size_t i = 0; i < out.size(); ++i) {
      if (!std::isfinite(from[i]))
        throw Error(fmt::format("{}: pixel x = {}, y = {}, band {} ({:g} nm): {} is not a finite value; a spectral image "
                                "with NaN or infinite values is refused",
                                path_, (i / B) % W, y0 + i / B / W, i % B, image_.wavelengths_nm()[i % B], from[i]));
      out[i] = from[i];
    }
  }

 private:
  std::string path_;
  SpectralImage image_;
};

}  // namespace

std::unique_ptr<SpectralImageSource> open_spectral_image(const std::string& path) {
  const std::string e = lower_case_extension(path);
  if (e == ".exr") return std::make_unique<SpectralExrSource>(path);
  if (e == ".hdr") return std::make_unique<EnviSource>(path);
  const std::filesystem::path p(path);
  for (const std::filesystem::path& header : {std::filesystem::path(path + ".hdr"), std::filesystem::path(p).replace_extension(".hdr"),
                                              std::filesystem::path(p).replace_extension(".HDR")})
    if (std::filesystem::is_regular_file(header)) return std::make_unique<EnviSource>(header.string());
  throw InvalidArgument(path + ": expected an ENVI header (.hdr, or a data file with one beside it) or a spectral OpenEXR "
                        "file (.exr)");
}

std::size_t rows_per_strip(std::size_t width, std::size_t height, std::size_t bands, std::size_t max_values) {
  const std::size_t row_values = std::max<std::size_t>(width * bands, 1);
  return std::clamp<std::size_t>(max_values / row_values, 1, std::max<std::size_t>(height, 1));
}

std::size_t rows_per_strip(const SpectralImageSource& source, std::size_t max_values) {
  return rows_per_strip(source.width(), source.height(), source.band_count(), max_values);
}

}  // namespace specshade
