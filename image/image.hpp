#pragma once
// In-memory images: ImageRGB (three channels per pixel) for RGB renders, previews and
// contact sheets, and SpectralImage (one value per pixel per wavelength band) for spectral
// renders. Pixel (0, 0) is the top-left corner, x to the right, y downwards; storage is
// row-major, top row first, channels (or bands) of a pixel adjacent.
//
// Storage is float: rounding a double to float adds at most 2^-24 ≈ 6e-8 relative error,
// far below anything visible and below the half/float precision of the EXR files these
// images end up in anyway, and it halves the memory of a large render.
//
// Sizes: each side 1..16384 pixels and at most 2^28 pixels in all; anything else throws
// InvalidArgument (a zero-sized image is a bug upstream, a larger one would need gigabytes).

#include <Eigen/Core>
#include <cstddef>
#include <span>
#include <vector>

namespace specshade {

inline constexpr int kMaxImageSide = 16384;
inline constexpr std::size_t kMaxImagePixels = std::size_t{1} << 28;

// Throws InvalidArgument unless 1 <= width, height <= kMaxImageSide and width * height <=
// kMaxImagePixels; `what` names the image in the message.
void validate_image_size(int width, int height, const char* what = "image");

class ImageRGB {
 public:
  // A width x height image filled with `value` (black by default).
  ImageRGB(int width, int height, const Eigen::Array3f& value = Eigen::Array3f::Zero());

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }

  // The pixel at (x, y), as a writable view: `image.at(x, y) = Eigen::Array3f(1, 0, 0);`
  // Throws InvalidArgument outside the image.
  Eigen::Map<Eigen::Array3f> at(int x, int y);
  Eigen::Map<const Eigen::Array3f> at(int x, int y) const;

  // True when (x, y) lies inside the image.
  bool contains(int x, int y) const { return x >= 0 && y >= 0 && x < width_ && y < height_; }

  void fill(const Eigen::Array3f& value);

  // Interleaved R, G, B floats, 3 * pixel_count() of them, row-major from the top row.
  float* data() { return values_.data(); }
  const float* data() const { return values_.data(); }

  bool operator==(const ImageRGB&) const = default;

 private:
  std::size_t offset(int x, int y) const;

  int width_;
  int height_;
  std::vector<float> values_;
};

// A spectral image: for each pixel, one value per wavelength band (e.g. spectral radiance in
// W·m⁻²·sr⁻¹ per band for an emissive render). Wavelengths in nm, finite, positive and
// strictly increasing; at most kMaxSpectralValues values in all.
class SpectralImage {
 public:
  static constexpr std::size_t kMaxSpectralValues = std::size_t{1} << 30;  // 4 GiB of float

  SpectralImage(int width, int height, std::vector<double> wavelengths_nm);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }
  std::size_t band_count() const { return wavelengths_nm_.size(); }
  const std::vector<double>& wavelengths_nm() const { return wavelengths_nm_; }

  // The value of band `band` at (x, y); throws InvalidArgument outside the image or bands.
  float& value(int x, int y, std::size_t band);
  float value(int x, int y, std::size_t band) const;

  // All bands of the pixel at (x, y), in wavelength order.
  std::span<float> spectrum(int x, int y);
  std::span<const float> spectrum(int x, int y) const;

  void fill(float value);

  // band_count() floats per pixel, pixels row-major from the top row.
  float* data() { return values_.data(); }
  const float* data() const { return values_.data(); }

  bool operator==(const SpectralImage&) const = default;

 private:
  std::size_t offset(int x, int y) const;

  int width_;
  int height_;
  std::vector<double> wavelengths_nm_;
  std::vector<float> values_;
};

}  // namespace specshade
