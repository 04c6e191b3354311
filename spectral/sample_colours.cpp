#include "spectral/sample_colours.hpp"

#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"

namespace specshade {

Eigen::RowVector3d CIE1931_RGB_luminance() { return Eigen::RowVector3d(0.17697, 0.81240, 0.01063); }

ColourCalculator::ColourCalculator(const SpectralDistribution& illuminant, ColourSettings settings)
    : settings_(std::move(settings)), space_(&rgb_colour_space(settings_.space)) {
  // Emissive samples are integrated on their own; the illuminant then only sets the white.
  const SpectralDistribution* sample_light = settings_.emissive ? nullptr : &illuminant;
  XYZ_weights_ = tristimulus_weights(settings_.observer, sample_light, settings_.method, settings_.shape);
  if (settings_.space == "cie-rgb") {
    if (settings_.observer != Observer::CIE1931_2deg)
      throw InvalidArgument("the cie-rgb space integrates the CIE 1931 2° r̄ḡb̄ functions; use --observer cie1931-2");
    CIE_RGB_weights_ = tristimulus_weights(cmfs_CIE1931_RGB(), CIE1931_RGB_luminance(), sample_light,
                                           settings_.method, settings_.shape);
  }
  // The perfect reflecting diffuser under the illuminant: the sum of the weights' columns.
  white_XYZ_ = settings_.emissive
                   ? Eigen::Vector3d(tristimulus_weights(settings_.observer, &illuminant, settings_.method, settings_.shape)
                                         .matrix.rowwise()
                                         .sum())
                   : Eigen::Vector3d(XYZ_weights_.matrix.rowwise().sum());
}

std::vector<SampleColour> ColourCalculator::colours(const MultiSpectralDistributions& samples) const {
  Eigen::Matrix3Xd XYZ = msds_to_XYZ(samples, XYZ_weights_);
  Eigen::Matrix3Xd RGB(3, XYZ.cols());
  if (CIE_RGB_weights_) RGB = msds_to_XYZ(samples, *CIE_RGB_weights_) / 100.0;
  if (settings_.emissive) {
    for (Eigen::Index i = 0; i < XYZ.cols(); ++i) {
      const double Y = XYZ(1, i);
      if (!(Y > 0.0))
        throw InvalidArgument("sample '" + samples.labels()[static_cast<std::size_t>(i)] +
                              "' has luminance Y <= 0; it cannot be normalised as an emissive spectrum");
      XYZ.col(i) *= 100.0 / Y;
      if (CIE_RGB_weights_) RGB.col(i) *= 100.0 / Y;
    }
  }
  const std::optional<Eigen::Vector3d> adapt_from =
      settings_.adaptation == ChromaticAdaptation::None ? std::nullopt : std::optional<Eigen::Vector3d>(white_XYZ_);
  std::vector<SampleColour> out;
  out.reserve(static_cast<std::size_t>(XYZ.cols()));
  for (Eigen::Index i = 0; i < XYZ.cols(); ++i) {
    SampleColour c;
    c.sample = samples.labels()[static_cast<std::size_t>(i)];
    c.XYZ = XYZ.col(i);
    c.xy = XYZ_to_xy(c.XYZ, XYZ_to_xy(white_XYZ_));
    c.Lab = XYZ_to_Lab(c.XYZ, white_XYZ_);
    if (CIE_RGB_weights_) {
      c.RGB = RGB.col(i);
      if (adapt_from)
        c.RGB = space_->XYZ_to_RGB * adapt(space_->RGB_to_XYZ * c.RGB, *adapt_from / adapt_from->y(),
                                           xy_to_XYZ(space_->white_xy), settings_.adaptation);
    } else {
      c.RGB = XYZ_to_RGB(c.XYZ / 100.0, *space_, adapt_from, settings_.adaptation);
    }
    // A relative 1e-9 of slack keeps rounding at the gamut's edge (a space's own white) inside.
    c.out_of_gamut = (c.RGB.array() < -1e-9).any() || (c.RGB.array() > 1.0 + 1e-9).any();
    out.push_back(std::move(c));
  }
  return out;
}

}  // namespace specshade
