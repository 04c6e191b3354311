#include "image/image.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"

namespace specshade {

void validate_image_size(int width, int height, const char* what) {
  const std::string size = std::to_string(width) + " x " + std::to_string(height);
  if (width < 1 || height < 1)
    throw InvalidArgument(std::string(what) + ": size " + size + " is empty (each side must be at least 1)");
  if (width > kMaxImageSide || height > kMaxImageSide)
    throw InvalidArgument(std::string(what) + ": size " + size + " exceeds " + std::to_string(kMaxImageSide) +
                          " pixels per side");
  if (static_cast<std::size_t>(width) * static_cast<std::size_t>(height) > kMaxImagePixels)
    throw InvalidArgument(std::string(what) + ": size " + size + " exceeds 2^28 pixels");
}

namespace {

std::string pixel_text(int x, int y, int width, int height) {
  return "(" + std::to_string(x) + ", " + std::to_string(y) + ") lies outside the " + std::to_string(width) + " x " +
         std::to_string(height) + " image";
}

}  // namespace

// ---- ImageRGB ----

ImageRGB::ImageRGB(int width, int height, const Eigen::Array3f& value) : width_(width), height_(height) {
  validate_image_size(width, height, "ImageRGB");
  values_.resize(3 * pixel_count());
  fill(value);
}

std::size_t ImageRGB::offset(int x, int y) const {
  if (!contains(x, y)) throw InvalidArgument("ImageRGB: pixel " + pixel_text(x, y, width_, height_));
  return 3 * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
}

Eigen::Map<Eigen::Array3f> ImageRGB::at(int x, int y) { return Eigen::Map<Eigen::Array3f>(values_.data() + offset(x, y)); }

Eigen::Map<const Eigen::Array3f> ImageRGB::at(int x, int y) const {
  return Eigen::Map<const Eigen::Array3f>(values_.data() + offset(x, y));
}

void ImageRGB::fill(const Eigen::Array3f& value) {
  for (std::size_t i = 0; i < values_.size(); i += 3) {
    values_[i] = value[0];
    values_[i + 1] = value[1];
    values_[i + 2] = value[2];
  }
}

// ---- Image8 ----

Image8::Image8(int width, int height) : width_(width), height_(height) {
  validate_image_size(width, height, "Image8");
  rgb_.assign(3 * pixel_count(), 0);
}

Image8::Image8(int width, int height, std::vector<std::uint8_t> rgb)
    : width_(width), height_(height), rgb_(std::move(rgb)) {
  validate_image_size(width, height, "Image8");
  if (rgb_.size() != 3 * pixel_count())
    throw InvalidArgument("Image8: " + std::to_string(rgb_.size()) + " bytes of RGB for a " + std::to_string(width) +
                          " x " + std::to_string(height) + " image, which needs " +
                          std::to_string(3 * pixel_count()));
}

std::uint8_t quantise_8bit(double display_value) {
  if (std::isnan(display_value)) return 0;
  return static_cast<std::uint8_t>(std::lround(255.0 * std::clamp(display_value, 0.0, 1.0)));
}

Image8 quantise_8bit(const ImageRGB& display_values) {
  Image8 image(display_values.width(), display_values.height());
  const float* values = display_values.data();
  std::uint8_t* bytes = image.data();
  for (std::size_t i = 0; i < 3 * image.pixel_count(); ++i) bytes[i] = quantise_8bit(values[i]);
  return image;
}

Image8 encode_srgb8(const ImageRGB& linear) {
  Image8 image(linear.width(), linear.height());
  const float* values = linear.data();
  std::uint8_t* bytes = image.data();
  for (std::size_t i = 0; i < 3 * image.pixel_count(); ++i) {
    const float v = values[i];
    const double clamped = std::isnan(v) ? 0.0 : std::clamp(static_cast<double>(v), 0.0, 1.0);
    bytes[i] = quantise_8bit(srgb_encode(clamped));
  }
  return image;
}

ImageRGB display_values(const Image8& image) {
  ImageRGB values(image.width(), image.height());
  float* out = values.data();
  const std::uint8_t* bytes = image.data();
  for (std::size_t i = 0; i < 3 * image.pixel_count(); ++i) out[i] = static_cast<float>(bytes[i]) / 255.0f;
  return values;
}

// ---- SpectralImage ----

SpectralImage::SpectralImage(int width, int height, std::vector<double> wavelengths_nm)
    : width_(width), height_(height), wavelengths_nm_(std::move(wavelengths_nm)) {
  validate_image_size(width, height, "SpectralImage");
  if (wavelengths_nm_.empty()) throw InvalidArgument("SpectralImage: no wavelength bands");
  for (std::size_t i = 0; i < wavelengths_nm_.size(); ++i) {
    const double wl = wavelengths_nm_[i];
    if (!std::isfinite(wl) || wl <= 0)
      throw InvalidArgument("SpectralImage: wavelength " + std::to_string(i) + " (" + std::to_string(wl) +
                            " nm) is not a positive finite number");
    if (i > 0 && !(wl > wavelengths_nm_[i - 1]))
      throw InvalidArgument("SpectralImage: wavelengths must increase strictly, but band " + std::to_string(i) + " (" +
                            std::to_string(wl) + " nm) follows " + std::to_string(wavelengths_nm_[i - 1]) + " nm");
  }
  if (wavelengths_nm_.size() > kMaxSpectralValues / pixel_count())
    throw InvalidArgument("SpectralImage: " + std::to_string(width) + " x " + std::to_string(height) + " pixels x " +
                          std::to_string(wavelengths_nm_.size()) + " bands exceeds 2^30 values");
  values_.assign(pixel_count() * wavelengths_nm_.size(), 0.0f);
}

std::size_t SpectralImage::offset(int x, int y) const {
  if (!(x >= 0 && y >= 0 && x < width_ && y < height_))
    throw InvalidArgument("SpectralImage: pixel " + pixel_text(x, y, width_, height_));
  return band_count() * (static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x));
}

float& SpectralImage::value(int x, int y, std::size_t band) {
  if (band >= band_count())
    throw InvalidArgument("SpectralImage: band " + std::to_string(band) + " out of " + std::to_string(band_count()));
  return values_[offset(x, y) + band];
}

float SpectralImage::value(int x, int y, std::size_t band) const {
  if (band >= band_count())
    throw InvalidArgument("SpectralImage: band " + std::to_string(band) + " out of " + std::to_string(band_count()));
  return values_[offset(x, y) + band];
}

std::span<float> SpectralImage::spectrum(int x, int y) { return {values_.data() + offset(x, y), band_count()}; }

std::span<const float> SpectralImage::spectrum(int x, int y) const {
  return {values_.data() + offset(x, y), band_count()};
}

void SpectralImage::fill(float value) { values_.assign(values_.size(), value); }

}  // namespace specshade
