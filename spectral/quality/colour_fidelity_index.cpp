#include "spectral/quality/colour_fidelity_index.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "spectral/colour/cam02_ucs.hpp"
#include "spectral/errors.hpp"
#include "spectral/quality/reference_illuminant.hpp"

namespace specshade {

namespace {

constexpr const char* kColourFidelityIndexName = "CIE 224 colour fidelity index";

// J'a'b' (columns) of the samples under power, the source's white at Y = 100, seen in CIE
// 224's viewing conditions.
Eigen::Matrix3Xd sample_Jpapbp(const MultiSpectralDistributions& cmfs, const MultiSpectralDistributions& samples,
                               const std::vector<double>& power, Eigen::VectorXd& hue_deg) {
  const Eigen::Map<const Eigen::VectorXd> p(power.data(), static_cast<Eigen::Index>(power.size()));
  const Eigen::MatrixX3d weights = cmfs.values().array().colwise() * p.array();
  const Eigen::Vector3d white = weights.colwise().sum().transpose();
  const double k = 100.0 / white.y();
  const Eigen::Matrix3Xd XYZ = k * (weights.transpose() * samples.values());
  CIECAM02ViewingConditions conditions;
  conditions.XYZ_w = k * white;
  conditions.L_A_cdm2 = 100.0;
  conditions.Y_b = 20.0;
  conditions.surround = kSurroundAverage;
  conditions.D = 1.0;
  const CIECAM02 model(conditions);
  Eigen::Matrix3Xd Jpapbp(3, XYZ.cols());
  hue_deg.resize(XYZ.cols());
  for (Eigen::Index i = 0; i < XYZ.cols(); ++i) {
    const CIECAM02Appearance appearance = model.appearance(XYZ.col(i));
    Jpapbp.col(i) = CIECAM02_to_CAM02UCS(appearance);
    hue_deg[i] = appearance.h_deg;
  }
  return Jpapbp;
}

// Signed area of the polygon through the points (shoelace formula).
double polygon_area(const std::array<Eigen::Vector2d, 16>& points) {
  double twice = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Eigen::Vector2d& u = points[i];
    const Eigen::Vector2d& v = points[(i + 1) % points.size()];
    twice += u.x() * v.y() - u.y() * v.x();
  }
  return 0.5 * twice;
}

}  // namespace

double delta_E_to_R_f(double delta_E, double scale_factor) {
  return 10.0 * std::log1p(std::exp((100.0 - scale_factor * delta_E) / 10.0));
}

ColourFidelityIndex colour_fidelity_index(const SpectralDistribution& test, const ColourFidelitySettings& settings) {
  if (settings.interval_nm != 5.0 && settings.interval_nm != 1.0)
    throw InvalidArgument(fmt::format("{}: interval {:g} nm, expected 1 (CIE 224) or 5", kColourFidelityIndexName, settings.interval_nm));
  const SpectralShape shape{380.0, 780.0, settings.interval_nm};
  const auto& cmfs_2 = cmfs_on_grid(Observer::CIE1931_2deg, shape);
  const auto& cmfs_10 = cmfs_on_grid(Observer::CIE1964_10deg, shape);
  const auto& samples = dataset_on_grid(
      settings.interval_nm == 1.0 ? "reflectances/cie224_2017_ces_1nm.csv" : "reflectances/cie224_2017_ces_5nm.csv",
      shape);
  if (samples.channel_count() != 99) throw InvalidArgument(std::string(kColourFidelityIndexName) + ": expected 99 colour evaluation samples");

  const std::vector<double> power_test = tabulate_test_source(test, shape, kColourFidelityIndexName);
  const CorrelatedColourTemperature cct = source_CCT(source_XYZ(cmfs_2, power_test), kColourFidelityIndexName);
  const ReferenceIlluminant reference = reference_illuminant_CIE2017(cct.cct_kelvin, shape, cmfs_10);

  Eigen::VectorXd hue_test, hue_reference;
  const Eigen::Matrix3Xd Jpapbp_test = sample_Jpapbp(cmfs_10, samples, power_test, hue_test);
  const Eigen::Matrix3Xd Jpapbp_reference = sample_Jpapbp(cmfs_10, samples, reference.power, hue_reference);

  ColourFidelityIndex result{};
  result.name = test.name();
  result.CCT_K = cct.cct_kelvin;
  result.Duv = cct.Duv;
  result.reference = reference.description;
  result.reference_daylight_fraction = reference.daylight_fraction;
  result.interval_nm = settings.interval_nm;
  result.method = fmt::format(
      "CIE 224:2017 / ANSI/IES TM-30-20, CIE 1964 10 deg observer (CCT: CIE 1931 2 deg), 380-780 nm at {:g} nm "
      "(test SPD: its own {} interpolation; CES: {:g} nm table), CIECAM02 L_A = 100 cd/m2, Y_b = 20, average "
      "surround, D = 1, CAM02-UCS, c_f = {:g}",
      settings.interval_nm, to_string(resolve_interpolation(test.interpolation(), test.wavelengths_nm())),
      settings.interval_nm, kCIE2017ScaleFactor);

  double sum_delta_E = 0.0;
  for (int i = 0; i < 99; ++i) {
    result.delta_E_i[i] = delta_E_CAM02UCS(Jpapbp_test.col(i), Jpapbp_reference.col(i));
    result.R_f_i[i] = delta_E_to_R_f(result.delta_E_i[i]);
    sum_delta_E += result.delta_E_i[i];
  }
  result.R_f = delta_E_to_R_f(sum_delta_E / 99.0);

  // TM-30 hue bins, by the reference hue angle.
  std::array<double, 16> bin_delta_E{};
  for (auto& bin : result.hue_bins) bin = {0, Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero(), 0.0, 0.0, 0.0};
  for (int i = 0; i < 99; ++i) {
    const int j = std::min(static_cast<int>(std::floor(hue_reference[i] / 22.5)), 15);
    auto& bin = result.hue_bins[j];
    ++bin.sample_count;
    bin.ab_test += Jpapbp_test.col(i).tail<2>();
    bin.ab_reference += Jpapbp_reference.col(i).tail<2>();
    bin_delta_E[j] += result.delta_E_i[i];
  }
  std::array<Eigen::Vector2d, 16> means_test, means_reference;
  for (int j = 0; j < 16; ++j) {
    auto& bin = result.hue_bins[j];
    if (bin.sample_count == 0)
      throw InvalidArgument(fmt::format("{}: no colour evaluation sample in hue bin {} under the reference", kColourFidelityIndexName, j + 1));
    bin.ab_test /= bin.sample_count;
    bin.ab_reference /= bin.sample_count;
    bin.R_f = delta_E_to_R_f(bin_delta_E[j] / bin.sample_count);
    const double theta = (22.5 * j + 11.25) * std::numbers::pi / 180.0;
    const Eigen::Vector2d shift = bin.ab_test - bin.ab_reference;
    const double norm = bin.ab_reference.norm();
    bin.R_cs_percent = 100.0 * (shift.x() * std::cos(theta) + shift.y() * std::sin(theta)) / norm;
    bin.R_hs = (-shift.x() * std::sin(theta) + shift.y() * std::cos(theta)) / norm;
    means_test[j] = bin.ab_test;
    means_reference[j] = bin.ab_reference;
  }
  result.R_g = 100.0 * polygon_area(means_test) / polygon_area(means_reference);

  bool finite = std::isfinite(result.CCT_K) && std::isfinite(result.Duv) && std::isfinite(result.R_f) &&
                std::isfinite(result.R_g);
  for (double r : result.R_f_i) finite = finite && std::isfinite(r);
  for (const auto& bin : result.hue_bins)
    finite = finite && std::isfinite(bin.R_f) && std::isfinite(bin.R_cs_percent) && std::isfinite(bin.R_hs) &&
             bin.ab_test.allFinite();
  if (!finite) throw InvalidArgument(std::string(kColourFidelityIndexName) + ": spectrum '" + test.name() + "' gives non-finite results");
  return result;
}

}  // namespace specshade
