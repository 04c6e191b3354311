#include "shading/scene/spectral_grid.hpp"

#include <cmath>

#include "spectral/cmfs.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {

SpectralGrid::SpectralGrid(const SpectralShape& shape) : shape_(shape), name_("spectral grid " + shape.to_string()) {
  shape_.validate();
  if (shape_.size() > static_cast<std::size_t>(kMaxBands))
    throw InvalidArgument(name_ + " has " + std::to_string(shape_.size()) + " wavelengths; at most " +
                          std::to_string(kMaxBands) + " are supported");
  wavelengths_nm_ = shape_.wavelengths_nm();
  const auto cmfs = cmfs_CIE1931_RGB().resampled(wavelengths_nm_);  // zero outside 380-780 nm
  to_CIE_RGB_ = cmfs.values().transpose() * shape_.interval_nm;
  normalise();
}

SpectralGrid::SpectralGrid(std::vector<double> wavelengths_nm, Eigen::Matrix<double, 3, Eigen::Dynamic> to_CIE_RGB,
                           std::string name)
    : name_(std::move(name)), wavelengths_nm_(std::move(wavelengths_nm)), to_CIE_RGB_(std::move(to_CIE_RGB)) {
  const std::size_t n = wavelengths_nm_.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxBands))
    throw InvalidArgument(name_ + " has " + std::to_string(n) + " wavelengths; 1 to " + std::to_string(kMaxBands) +
                          " are supported");
  if (static_cast<std::size_t>(to_CIE_RGB_.cols()) != n)
    throw InvalidArgument(name_ + ": " + std::to_string(to_CIE_RGB_.cols()) + " weight columns for " + std::to_string(n) +
                          " wavelengths");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(wavelengths_nm_[i]) || (i > 0 && !(wavelengths_nm_[i] > wavelengths_nm_[i - 1])))
      throw InvalidArgument(name_ + ": wavelengths must be finite and increasing");
  if (!to_CIE_RGB_.allFinite()) throw InvalidArgument(name_ + ": weights must be finite");
  const double span = wavelengths_nm_.back() - wavelengths_nm_.front();
  shape_ = {wavelengths_nm_.front(), wavelengths_nm_.back(), n > 1 ? span / static_cast<double>(n - 1) : 1.0};
  normalise();
}

// Scale so that E = 1 has Y = 1.
void SpectralGrid::normalise() {
  const Eigen::RowVector3d l = CIE1931_RGB_luminance();
  const double Y_of_E = (l * to_CIE_RGB_.rowwise().sum()).value();
  if (!(Y_of_E > 0.0)) throw InvalidArgument(name_ + " lies outside the r̄ḡb̄ table");
  to_CIE_RGB_ /= Y_of_E;
  luminance_row_ = l * to_CIE_RGB_;
}

Spectrum SpectralGrid::sample(const SpectralDistribution& sd) const {
  const auto v = sd.sample(wavelengths_nm_);
  return Eigen::Map<const Eigen::ArrayXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

double CIE_RGB_luminance(const RGB& rgb) { return (CIE1931_RGB_luminance() * rgb.matrix()).value(); }

}  // namespace specshade
