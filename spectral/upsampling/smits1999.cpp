#include "spectral/upsampling/smits1999.hpp"

#include <array>

#include "spectral/datasets.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

namespace {

enum Basis { White, Cyan, Magenta, Yellow, Red, Green, Blue };

// The seven bases on kUpsamplingShape (471 x 7), columns in the order of Basis.
const Eigen::MatrixXd& basis_on_upsampling_shape() {
  static const Eigen::MatrixXd values = [] {
    const MultiSpectralDistributions& basis = smits1999_basis();
    const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
    constexpr std::array<const char*, 7> names{"white", "cyan", "magenta", "yellow", "red", "green", "blue"};
    Eigen::MatrixXd out(static_cast<Eigen::Index>(nodes.size()), 7);
    for (int c = 0; c < 7; ++c) {
      const std::vector<double> v = basis.channel(names[static_cast<std::size_t>(c)]).sample(nodes);
      for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i), c) = v[i];
    }
    return out;
  }();
  return values;
}

}  // namespace

const MultiSpectralDistributions& smits1999_basis() { return dataset("upsampling/smits1999_basis.csv").distributions; }

SpectralDistribution smits1999_spectrum(const Eigen::Vector3d& rgb) {
  check_upsampling_rgb(rgb, "smits1999");
  const double r = rgb[0], g = rgb[1], b = rgb[2];
  Eigen::Matrix<double, 7, 1> w = Eigen::Matrix<double, 7, 1>::Zero();
  if (r <= g && r <= b) {  // red smallest: white, then cyan (g, b), then green or blue
    w[White] = r;
    if (g <= b) {
      w[Cyan] = g - r;
      w[Blue] = b - g;
    } else {
      w[Cyan] = b - r;
      w[Green] = g - b;
    }
  } else if (g <= r && g <= b) {  // green smallest: white, magenta (r, b), red or blue
    w[White] = g;
    if (r <= b) {
      w[Magenta] = r - g;
      w[Blue] = b - r;
    } else {
      w[Magenta] = b - g;
      w[Red] = r - b;
    }
  } else {  // blue smallest: white, yellow (r, g), red or green
    w[White] = b;
    if (r <= g) {
      w[Yellow] = r - b;
      w[Green] = g - r;
    } else {
      w[Yellow] = g - b;
      w[Red] = r - g;
    }
  }
  const Eigen::VectorXd values = basis_on_upsampling_shape() * w;
  return SpectralDistribution(kUpsamplingShape.wavelengths_nm(), std::vector<double>(values.begin(), values.end()),
                              "smits1999", Interpolation::Linear);
}

}  // namespace specshade
