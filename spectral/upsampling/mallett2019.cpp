#include "spectral/upsampling/mallett2019.hpp"

#include "spectral/datasets.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

namespace {

// The bases on kUpsamplingShape (471 x 3).
const Eigen::MatrixXd& basis_on_upsampling_shape() {
  static const Eigen::MatrixXd values = [] {
    const MultiSpectralDistributions& basis = mallett2019_basis();
    const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
    Eigen::MatrixXd out(static_cast<Eigen::Index>(nodes.size()), 3);
    const char* names[3] = {"red", "green", "blue"};
    for (int c = 0; c < 3; ++c) {
      const std::vector<double> v = basis.channel(names[c]).sample(nodes);
      for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i), c) = v[i];
    }
    return out;
  }();
  return values;
}

}  // namespace

const MultiSpectralDistributions& mallett2019_basis() {
  return dataset("upsampling/mallett2019_srgb_basis.csv").distributions;
}

SpectralDistribution mallett2019_spectrum(const Eigen::Vector3d& rgb) {
  check_upsampling_rgb(rgb, "mallett2019");
  const Eigen::VectorXd values = basis_on_upsampling_shape() * rgb;
  return SpectralDistribution(kUpsamplingShape.wavelengths_nm(), std::vector<double>(values.begin(), values.end()),
                              "mallett2019", Interpolation::Linear);
}

}  // namespace specshade
