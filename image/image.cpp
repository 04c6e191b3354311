#include "image/image.hpp"

#include <cmath>
#include <string>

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
