#include "spectral/paper_colours.hpp"

#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {

PaperColours::PaperColours(const SpectralDistribution& light, std::string_view space, const SpectralShape& shape) {
  shape.validate();
  const RGBColourSpace& target = rgb_colour_space(space);  // throws for an unknown name
  const std::string name = "paper colours under '" + light.name() + "' on " + shape.to_string();
  Eigen::Matrix3d to_space;
  if (space == "cie-rgb") {
    weights_ = point_sampling_weights(cmfs_CIE1931_RGB(), nullptr, shape, name);
    to_space.setIdentity();
  } else {
    // ∫ x̄ I is in the CIE's luminance unit 1/0.17697 of r̄ḡb̄'s: the CIE RGB matrix maps
    // r̄ḡb̄ integrals to x̄ȳz̄ integrals times 0.17697 (x̄ = M r̄ / 0.17697); here XYZ integrals
    // are scaled by 0.17697 so that every space shares the r̄ḡb̄ scale.
    weights_ = point_sampling_weights(cmfs_XYZ(Observer::CIE1931_2deg), nullptr, shape, name);
    to_space = target.XYZ_to_RGB * 0.17697;
  }
  // c̄ Δλ times the light (in this order: c̄ Δλ first), then into the space.
  const auto I = light.sample(weights_.wavelengths_nm);
  const Eigen::Map<const Eigen::RowVectorXd> light_row(I.data(), static_cast<Eigen::Index>(I.size()));
  weights_.matrix = to_space * (weights_.matrix.array().rowwise() * light_row.array()).matrix();
  C_s_ = weights_.matrix.rowwise().sum();
  // Luminance of C_s: through the space's own luminance row (the middle row of RGB_to_XYZ).
  luminance_of_C_s_ = space == "cie-rgb" ? (CIE1931_RGB_luminance() * C_s_).value()
                                         : (target.RGB_to_XYZ.row(1) * C_s_).value();
  if (!(luminance_of_C_s_ > 0.0))
    throw InvalidArgument("paper colours: light '" + light.name() + "' has no luminance on " + shape.to_string());
}

Eigen::Vector3d PaperColours::C_0(const SpectralDistribution& reflectance) const {
  const auto R = reflectance.sample(weights_.wavelengths_nm);
  return weights_.matrix * Eigen::Map<const Eigen::VectorXd>(R.data(), static_cast<Eigen::Index>(R.size()));
}

}  // namespace specshade
