#include "spectral/upsampling/upsampling_space.hpp"

#include <Eigen/LU>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <memory>
#include <mutex>

#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/daylight.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/integration/tristimulus_weights.hpp"

namespace specshade {

namespace {

constexpr std::array<std::string_view, 4> kSpaceNames{"srgb", "display-p3", "rec2020", "acescg"};

UpsamplingSpace build_space(std::string_view name) {
  UpsamplingSpace space;
  space.name = std::string(name);
  space.rgb_space = &rgb_colour_space(name);
  space.wavelengths_nm = kUpsamplingShape.wavelengths_nm();
  const SpectralDistribution white =
      name == "acescg" ? sd_CIE_illuminant_D_series(space.rgb_space->white_xy) : illuminant("D65");
  space.white_illuminant = white.resampled(space.wavelengths_nm);
  TristimulusWeights weights = point_sampling_weights(cmfs_XYZ(Observer::CIE1931_2deg), &space.white_illuminant,
                                                      kUpsamplingShape, "upsampling " + space.name);
  normalise(weights, Eigen::RowVector3d(0.0, 1.0, 0.0), 1.0);
  space.XYZ_weights = weights.matrix;
  space.white_XYZ = space.XYZ_weights.rowwise().sum();
  const Eigen::Vector2d white_xy(space.white_XYZ.x() / space.white_XYZ.sum(), space.white_XYZ.y() / space.white_XYZ.sum());
  space.RGB_to_XYZ = normalised_primary_matrix(space.rgb_space->primary_red_xy, space.rgb_space->primary_green_xy,
                                               space.rgb_space->primary_blue_xy, white_xy);
  space.XYZ_to_RGB = space.RGB_to_XYZ.inverse();
  return space;
}

}  // namespace

Eigen::Vector3d UpsamplingSpace::Lab_of_XYZ(const Eigen::Vector3d& XYZ) const { return XYZ_to_Lab(XYZ, white_XYZ); }

Eigen::Vector3d UpsamplingSpace::XYZ_of_reflectance(const Eigen::Ref<const Eigen::VectorXd>& reflectance) const {
  if (reflectance.size() != XYZ_weights.cols())
    throw InvalidArgument(fmt::format("upsampling: expected {} reflectance samples, got {}", XYZ_weights.cols(),
                                      reflectance.size()));
  return XYZ_weights * reflectance;
}

Eigen::Vector3d UpsamplingSpace::RGB_of_reflectance(const Eigen::Ref<const Eigen::VectorXd>& reflectance) const {
  return XYZ_to_RGB * XYZ_of_reflectance(reflectance);
}

const UpsamplingSpace& upsampling_space(std::string_view name) {
  static std::once_flag once;
  static std::array<std::unique_ptr<UpsamplingSpace>, kSpaceNames.size()> spaces;
  std::call_once(once, [] {
    for (std::size_t i = 0; i < kSpaceNames.size(); ++i)
      spaces[i] = std::make_unique<UpsamplingSpace>(build_space(kSpaceNames[i]));
  });
  for (std::size_t i = 0; i < kSpaceNames.size(); ++i)
    if (kSpaceNames[i] == name) return *spaces[i];
  throw InvalidArgument(fmt::format("unknown upsampling colour space '{}' (expected srgb, display-p3, rec2020 or acescg)",
                                    name));
}

std::vector<std::string> upsampling_space_names() { return {kSpaceNames.begin(), kSpaceNames.end()}; }

void check_upsampling_rgb(const Eigen::Vector3d& rgb, std::string_view what) {
  for (int i = 0; i < 3; ++i)
    if (!std::isfinite(rgb[i]) || rgb[i] < 0.0 || rgb[i] > 1.0)
      throw InvalidArgument(fmt::format("{}: linear RGB components must be finite and in [0, 1], got ({}, {}, {})", what,
                                        rgb[0], rgb[1], rgb[2]));
}

Eigen::MatrixXd channels_on_upsampling_shape(const MultiSpectralDistributions& basis, std::span<const char* const> names) {
  const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
  Eigen::MatrixXd out(static_cast<Eigen::Index>(nodes.size()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t c = 0; c < names.size(); ++c) {
    const std::vector<double> v = basis.channel(names[c]).sample(nodes);
    for (std::size_t i = 0; i < v.size(); ++i) out(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(c)) = v[i];
  }
  return out;
}

}  // namespace specshade
