#include "spectral/upsampling/smits1999.hpp"

#include <array>

#include "spectral/datasets.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

namespace {

enum Basis { White, Cyan, Magenta, Yellow, Red, Green, Blue };

// The seven bases on kUpsamplingShape (471 x 7), columns in the order of Basis.
const Eigen::MatrixXd& smits1999_bases_on_upsampling_shape() {
  static constexpr std::array<const char*, 7> names{"white", "cyan", "magenta", "yellow", "red", "green", "blue"};
  static const Eigen::MatrixXd values = channels_on_upsampling_shape(smits1999_basis(), names);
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
  const Eigen::VectorXd values = smits1999_bases_on_upsampling_shape() * w;
  return SpectralDistribution(kUpsamplingShape.wavelengths_nm(), std::vector<double>(values.begin(), values.end()),
                              "smits1999", Interpolation::Linear);
}

}  // namespace specshade
