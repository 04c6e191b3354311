#include "spectral/upsampling/mallett2019.hpp"

#include "spectral/datasets.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

namespace {

// The bases on kUpsamplingShape (471 x 3).
const Eigen::MatrixXd& mallett2019_bases_on_upsampling_shape() {
  static const char* const names[] = {"red", "green", "blue"};
  static const Eigen::MatrixXd values = channels_on_upsampling_shape(mallett2019_basis(), names);
  return values;
}

}  // namespace

const MultiSpectralDistributions& mallett2019_basis() {
  return dataset("upsampling/mallett2019_srgb_basis.csv").distributions;
}

SpectralDistribution mallett2019_spectrum(const Eigen::Vector3d& rgb) {
  check_upsampling_rgb(rgb, "mallett2019");
  const Eigen::VectorXd values = mallett2019_bases_on_upsampling_shape() * rgb;
  return SpectralDistribution(kUpsamplingShape.wavelengths_nm(), std::vector<double>(values.begin(), values.end()),
                              "mallett2019", Interpolation::Linear);
}

}  // namespace specshade
