#include "analysis/colour_error.hpp"

#include <cmath>
#include <string>

#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

void check_white(const Eigen::Vector3d& white_XYZ) {
  if (!white_XYZ.allFinite() || (white_XYZ.array() <= 0.0).any())
    throw InvalidArgument("colour error: the white XYZ must be finite with every component > 0");
}

}  // namespace

Eigen::Vector3d CIE_RGB_to_Lab(const Eigen::Array3d& CIE_RGB, const Eigen::Vector3d& white_XYZ) {
  check_white(white_XYZ);
  if (!CIE_RGB.allFinite()) throw InvalidArgument("CIE_RGB_to_Lab: the RGB colour is not finite");
  const Eigen::Vector3d XYZ = rgb_colour_space("cie-rgb").RGB_to_XYZ * CIE_RGB.matrix();
  return XYZ_to_Lab(XYZ, white_XYZ);
}

DeltaEImage delta_E00_image(const ImageRGB& reference_CIE_RGB, const Eigen::Vector3d& reference_white_XYZ,
                            const ImageRGB& test_CIE_RGB, const Eigen::Vector3d& test_white_XYZ) {
  if (reference_CIE_RGB.width() != test_CIE_RGB.width() || reference_CIE_RGB.height() != test_CIE_RGB.height())
    throw InvalidArgument("delta_E00_image: the reference is " + std::to_string(reference_CIE_RGB.width()) + " x " +
                          std::to_string(reference_CIE_RGB.height()) + " pixels but the test image is " +
                          std::to_string(test_CIE_RGB.width()) + " x " + std::to_string(test_CIE_RGB.height()));
  check_white(reference_white_XYZ);
  check_white(test_white_XYZ);
  const Eigen::Matrix3d M = rgb_colour_space("cie-rgb").RGB_to_XYZ;
  DeltaEImage result;
  const std::size_t n = reference_CIE_RGB.pixel_count();
  result.delta_E.assign(n, 0.0);
  const float* reference = reference_CIE_RGB.data();
  const float* test = test_CIE_RGB.data();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d a = Eigen::Map<const Eigen::Vector3f>(reference + 3 * i).cast<double>();
    const Eigen::Vector3d b = Eigen::Map<const Eigen::Vector3f>(test + 3 * i).cast<double>();
    if (!a.allFinite() || !b.allFinite()) {
      ++result.non_finite_count;
      continue;
    }
    result.delta_E[i] = delta_E_CIE2000(XYZ_to_Lab(M * a, reference_white_XYZ), XYZ_to_Lab(M * b, test_white_XYZ));
  }
  return result;
}

DeltaEImage delta_E00_image(const ImageRGB& reference_CIE_RGB, const ImageRGB& test_CIE_RGB,
                            const Eigen::Vector3d& white_XYZ) {
  return delta_E00_image(reference_CIE_RGB, white_XYZ, test_CIE_RGB, white_XYZ);
}

}  // namespace specshade
