#pragma once
// In-memory images: ImageRGB (three channels per pixel) for RGB renders, previews and
// contact sheets, Image8 (three bytes per pixel) for what a display or a PNG file shows,
// and SpectralImage (one value per pixel per wavelength band) for spectral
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
#include <cstdint>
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

// An 8-bit RGB image: display bytes (sRGB-encoded values, a device's levels...) as a PNG
// file or a report holds them. Same layout and size limits as ImageRGB, 3 bytes a pixel.
class Image8 {
 public:
  // A width x height black image.
  Image8(int width, int height);
  // Takes `rgb` (3 bytes a pixel, row-major from the top row); throws InvalidArgument for a
  // bad size or a buffer of the wrong length.
  Image8(int width, int height, std::vector<std::uint8_t> rgb);

  int width() const { return width_; }
  int height() const { return height_; }
  std::size_t pixel_count() const { return static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_); }

  // Interleaved R, G, B bytes, 3 * pixel_count() of them, row-major from the top row.
  std::uint8_t* data() { return rgb_.data(); }
  const std::uint8_t* data() const { return rgb_.data(); }
  const std::vector<std::uint8_t>& bytes() const { return rgb_; }

  bool operator==(const Image8&) const = default;

 private:
  int width_;
  int height_;
  std::vector<std::uint8_t> rgb_;
};

// The one conversion of a display value to a byte: round(255 · clamp(value, 0, 1)), halves
// away from zero (std::lround); NaN gives 0.
std::uint8_t quantise_8bit(double display_value);

// quantise_8bit of every channel of an image of display values in [0, 1].
Image8 quantise_8bit(const ImageRGB& display_values);

// Linear RGB -> 8-bit sRGB-encoded bytes: quantise_8bit(srgb_encode(v)) with the IEC 61966-2-1
// transfer function, v clamped to [0, 1] first (NaN becomes 0).
Image8 encode_srgb8(const ImageRGB& linear);

// byte / 255 of every channel: the display values 0…1 of an 8-bit image (for composing).
ImageRGB display_values(const Image8& image);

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
