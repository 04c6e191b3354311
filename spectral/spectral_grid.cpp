#include "spectral/spectral_grid.hpp"

#include <cmath>
#include <string>
#include <utility>

#include "spectral/cmfs.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {

SpectralGrid::SpectralGrid(const SpectralShape& shape) {
  const std::string name = "spectral grid " + shape.to_string();
  shape.validate();
  if (shape.size() > static_cast<std::size_t>(kMaxBands))
    throw InvalidArgument(name + " has " + std::to_string(shape.size()) + " wavelengths; at most " +
                          std::to_string(kMaxBands) + " are supported");
  weights_ = point_sampling_weights(cmfs_CIE1931_RGB(), nullptr, shape, name);  // zero outside 380-780 nm
  normalise();
}

SpectralGrid::SpectralGrid(TristimulusWeights rule) : weights_(std::move(rule)) {
  const std::string& name = weights_.name;
  const std::vector<double>& wavelengths_nm = weights_.wavelengths_nm;
  const std::size_t n = wavelengths_nm.size();
  if (n == 0 || n > static_cast<std::size_t>(kMaxBands))
    throw InvalidArgument(name + " has " + std::to_string(n) + " wavelengths; 1 to " + std::to_string(kMaxBands) +
                          " are supported");
  if (static_cast<std::size_t>(weights_.matrix.cols()) != n)
    throw InvalidArgument(name + ": " + std::to_string(weights_.matrix.cols()) + " weight columns for " +
                          std::to_string(n) + " wavelengths");
  for (std::size_t i = 0; i < n; ++i)
    if (!std::isfinite(wavelengths_nm[i]) || (i > 0 && !(wavelengths_nm[i] > wavelengths_nm[i - 1])))
      throw InvalidArgument(name + ": wavelengths must be finite and increasing");
  if (!weights_.matrix.allFinite()) throw InvalidArgument(name + ": weights must be finite");
  weights_.shape = spanning_shape(wavelengths_nm);
  normalise();
}

// Scale so that E = 1 has Y = 1.
void SpectralGrid::normalise() {
  const Eigen::RowVector3d l = CIE1931_RGB_luminance();
  specshade::normalise(weights_, l, 1.0);
  luminance_row_ = l * weights_.matrix;
}

Spectrum SpectralGrid::sample(const SpectralDistribution& sd) const {
  const auto v = sd.sample(weights_.wavelengths_nm);
  return Eigen::Map<const Eigen::ArrayXd>(v.data(), static_cast<Eigen::Index>(v.size()));
}

double CIE_RGB_luminance(const RGB& rgb) { return (CIE1931_RGB_luminance() * rgb.matrix()).value(); }

}  // namespace specshade
