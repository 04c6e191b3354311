#include "spectral/quality/colour_rendering_index.hpp"

#include <fmt/format.h>

#include <cmath>

#include "spectral/errors.hpp"
#include "spectral/quality/reference_illuminant.hpp"

namespace specshade {

namespace {

constexpr const char* kColourRenderingIndexName = "CIE 13.3 colour rendering index";
constexpr const char* kSamples = "reflectances/cie_cri_tcs.csv";

Eigen::Vector2d uv_1960(const Eigen::Vector3d& XYZ) {
  const double d = XYZ.x() + 15.0 * XYZ.y() + 3.0 * XYZ.z();
  return {4.0 * XYZ.x() / d, 6.0 * XYZ.y() / d};
}

// c and d of CIE 13.3 §5.5.
double c_of(const Eigen::Vector2d& uv) { return (4.0 - uv.x() - 10.0 * uv.y()) / uv.y(); }
double d_of(const Eigen::Vector2d& uv) { return (1.708 * uv.y() + 0.404 - 1.481 * uv.x()) / uv.y(); }

// XYZ of the samples (columns) under power, the source normalised to Y = 100.
Eigen::Matrix3Xd sample_XYZ(const MultiSpectralDistributions& cmfs, const MultiSpectralDistributions& samples,
                            const std::vector<double>& power) {
  const Eigen::Map<const Eigen::VectorXd> p(power.data(), static_cast<Eigen::Index>(power.size()));
  const Eigen::MatrixX3d weights = cmfs.values().array().colwise() * p.array();
  const double k = 100.0 / weights.col(1).sum();
  return k * (weights.transpose() * samples.values());
}

// CIE 1964 U*V*W* of a colour of luminance factor Y (white Y = 100) and chromaticity uv,
// relative to the white uv_white.
Eigen::Vector3d UVW(double Y, const Eigen::Vector2d& uv, const Eigen::Vector2d& uv_white) {
  const double W = 25.0 * std::cbrt(Y) - 17.0;
  return {13.0 * W * (uv.x() - uv_white.x()), 13.0 * W * (uv.y() - uv_white.y()), W};
}

}  // namespace

ColourRenderingIndex colour_rendering_index(const SpectralDistribution& test, const ColourRenderingSettings& settings) {
  if (settings.interval_nm != 5.0 && settings.interval_nm != 1.0)
    throw InvalidArgument(fmt::format("{}: interval {:g} nm, expected 5 (CIE 13.3) or 1", kColourRenderingIndexName, settings.interval_nm));
  const SpectralShape shape{380.0, 780.0, settings.interval_nm};
  const auto& cmfs = cmfs_on_grid(Observer::CIE1931_2deg, shape);
  const auto& samples = dataset_on_grid(kSamples, shape);
  if (samples.channel_count() != 14) throw InvalidArgument(std::string(kColourRenderingIndexName) + ": expected 14 test colour samples");

  const std::vector<double> power_test = tabulate_test_source(test, shape, kColourRenderingIndexName);
  const Eigen::Vector3d XYZ_test_source = source_XYZ(cmfs, power_test);
  const CorrelatedColourTemperature cct = source_CCT(XYZ_test_source, kColourRenderingIndexName);
  const ReferenceIlluminant reference = reference_illuminant_CIE1995(cct.cct_kelvin, shape);

  const Eigen::Vector2d uv_k = uv_1960(XYZ_test_source);
  const Eigen::Vector2d uv_r = uv_1960(source_XYZ(cmfs, reference.power));
  const double c_k = c_of(uv_k), d_k = d_of(uv_k), c_r = c_of(uv_r), d_r = d_of(uv_r);

  const Eigen::Matrix3Xd XYZ_test = sample_XYZ(cmfs, samples, power_test);
  const Eigen::Matrix3Xd XYZ_reference = sample_XYZ(cmfs, samples, reference.power);

  ColourRenderingIndex result{};
  result.name = test.name();
  result.CCT_K = cct.cct_kelvin;
  result.Duv = cct.Duv;
  result.reference = reference.description;
  result.interval_nm = settings.interval_nm;
  result.method = fmt::format(
      "CIE 13.3-1995, CIE 1931 2 deg observer, 380-780 nm at {:g} nm (test SPD: its own {} interpolation; "
      "TCS: {})",
      settings.interval_nm, to_string(resolve_interpolation(test.interpolation(), test.wavelengths_nm())),
      settings.interval_nm == 5.0 ? "tabulated 5 nm values" : "Sprague-interpolated from 5 nm");
  result.DC = (uv_k - uv_r).norm();
  result.DC_within_tolerance = result.DC < kCRIMaximumDC;

  double sum_R = 0.0;
  for (int i = 0; i < 14; ++i) {
    const Eigen::Vector2d uv_ki = uv_1960(XYZ_test.col(i));
    const double c_ki = c_of(uv_ki), d_ki = d_of(uv_ki);
    const double denominator = 16.518 + 1.481 * (c_r / c_k) * c_ki - (d_r / d_k) * d_ki;
    const Eigen::Vector2d uv_adapted{(10.872 + 0.404 * (c_r / c_k) * c_ki - 4.0 * (d_r / d_k) * d_ki) / denominator,
                                     5.520 / denominator};
    const Eigen::Vector3d UVW_test = UVW(XYZ_test(1, i), uv_adapted, uv_r);
    const Eigen::Vector3d UVW_reference = UVW(XYZ_reference(1, i), uv_1960(XYZ_reference.col(i)), uv_r);
    result.delta_E[i] = (UVW_test - UVW_reference).norm();
    result.R[i] = 100.0 - 4.6 * result.delta_E[i];
    if (i < 8) sum_R += result.R[i];
  }
  result.Ra = sum_R / 8.0;

  bool finite = std::isfinite(result.CCT_K) && std::isfinite(result.Duv) && std::isfinite(result.DC) &&
                std::isfinite(result.Ra);
  for (double r : result.R) finite = finite && std::isfinite(r);
  if (!finite) throw InvalidArgument(std::string(kColourRenderingIndexName) + ": spectrum '" + test.name() + "' gives non-finite results");
  return result;
}

}  // namespace specshade
