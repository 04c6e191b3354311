#include "spectral/quality/reference_illuminant.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>

#include "spectral/blackbody.hpp"
#include "spectral/datasets.hpp"
#include "spectral/daylight.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr double kFirstNm = 380.0, kLastNm = 780.0;
constexpr double kMaxDaylightKelvin = 25000.0;  // CIE 015:2018 §4.1.2 defines daylight to 25000 K

std::string who(std::string_view metric, const SpectralDistribution& sd) {
  return std::string(metric) + ": spectrum" + (sd.name().empty() ? std::string() : " '" + sd.name() + "'");
}

std::vector<double> planckian_power(double cct_K, const SpectralShape& shape) {
  std::vector<double> power(shape.size());
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = planck_law(shape.wavelength_nm(i), cct_K);
  return power;
}

std::vector<double> daylight_power(double cct_K, const SpectralShape& shape) {
  return sd_CIE_illuminant_D_series(CCT_to_xy_CIE_D(cct_K)).sample(shape.wavelengths_nm());
}

template <class Load>
const MultiSpectralDistributions& cached(const std::string& key, Load load) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<MultiSpectralDistributions>> cache;
  const std::lock_guard lock(mutex);
  if (const auto it = cache.find(key); it != cache.end()) return *it->second;
  return *cache.emplace(key, std::make_unique<MultiSpectralDistributions>(load())).first->second;
}

}  // namespace

std::vector<double> tabulate_test_source(const SpectralDistribution& sd, const SpectralShape& shape,
                                         std::string_view metric) {
  if (sd.size() == 0) throw InvalidArgument(who(metric, sd) + " is empty");
  const auto& wavelengths = sd.wavelengths_nm();
  const double first = wavelengths.front(), last = wavelengths.back();
  if (first > kFirstNm + 1e-9 || last < kLastNm - 1e-9)
    throw InvalidArgument(fmt::format(
        "{} covers {:g}-{:g} nm; the metric needs 380-780 nm and does not extend a measurement (pad it "
        "explicitly if the missing ends are known to be dark)",
        who(metric, sd), first, last));
  for (std::size_t i = 0; i < sd.size(); ++i)
    if (wavelengths[i] >= kFirstNm - 1e-9 && wavelengths[i] <= kLastNm + 1e-9 && sd.values()[i] < 0.0)
      throw InvalidArgument(fmt::format("{} has negative power {:g} at {:g} nm (clip measurement noise to 0 first)",
                                        who(metric, sd), sd.values()[i], wavelengths[i]));
  std::vector<double> power = sd.sample(shape.wavelengths_nm());
  // A non-negative table can still interpolate below zero (Sprague's overshoot next to a
  // dark band); power is never negative, so such values are taken as 0.
  for (double& p : power) {
    if (!std::isfinite(p)) throw InvalidArgument(who(metric, sd) + " has a non-finite value");
    p = std::max(p, 0.0);
  }
  return power;
}

Eigen::Vector3d source_XYZ(const MultiSpectralDistributions& cmfs, const std::vector<double>& power) {
  const Eigen::Map<const Eigen::VectorXd> p(power.data(), static_cast<Eigen::Index>(power.size()));
  return cmfs.values().transpose() * p;
}

CorrelatedColourTemperature source_CCT(const Eigen::Vector3d& XYZ_2deg, std::string_view metric) {
  const double sum = XYZ_2deg.sum();
  if (!(XYZ_2deg.y() > 0.0) || !(sum > 0.0) || !XYZ_2deg.allFinite())
    throw InvalidArgument(std::string(metric) + ": the source has no luminance (Y <= 0) over 380-780 nm");
  const CorrelatedColourTemperature cct = xy_to_CCT({XYZ_2deg.x() / sum, XYZ_2deg.y() / sum});
  if (!(cct.cct_kelvin > 1000.0 * (1.0 + 1e-6)) || cct.cct_kelvin > kMaxDaylightKelvin)
    throw InvalidArgument(fmt::format("{}: CCT {:.0f} K is outside 1000-25000 K, where no reference illuminant is "
                                      "defined",
                                      metric, cct.cct_kelvin));
  return cct;
}

ReferenceIlluminant reference_illuminant_CIE1995(double cct_K, const SpectralShape& shape) {
  if (cct_K < 5000.0) return {planckian_power(cct_K, shape), 0.0, fmt::format("Planckian {:.1f} K", cct_K)};
  return {daylight_power(cct_K, shape), 1.0, fmt::format("CIE daylight {:.1f} K", cct_K)};
}

ReferenceIlluminant reference_illuminant_CIE2017(double cct_K, const SpectralShape& shape,
                                                 const MultiSpectralDistributions& cmfs_10deg) {
  if (cct_K < 4000.0) return {planckian_power(cct_K, shape), 0.0, fmt::format("Planckian {:.1f} K", cct_K)};
  if (cct_K > 5000.0) return {daylight_power(cct_K, shape), 1.0, fmt::format("CIE daylight {:.1f} K", cct_K)};
  const std::vector<double> planckian = planckian_power(cct_K, shape), daylight = daylight_power(cct_K, shape);
  const double Y_P = source_XYZ(cmfs_10deg, planckian).y(), Y_D = source_XYZ(cmfs_10deg, daylight).y();
  const double m = (cct_K - 4000.0) / 1000.0;
  std::vector<double> power(planckian.size());
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = (1.0 - m) * planckian[i] / Y_P + m * daylight[i] / Y_D;
  return {std::move(power), m,
          fmt::format("mix {:.1f} % Planckian + {:.1f} % CIE daylight, {:.1f} K", 100.0 * (1.0 - m), 100.0 * m, cct_K)};
}

const MultiSpectralDistributions& cmfs_on_grid(Observer observer, const SpectralShape& shape) {
  return cached("cmfs " + to_string(observer) + " " + shape.to_string(),
                [&] { return cmfs_XYZ(observer).resampled(shape.wavelengths_nm()); });
}

const MultiSpectralDistributions& dataset_on_grid(std::string_view path, const SpectralShape& shape) {
  return cached("dataset " + std::string(path) + " " + shape.to_string(),
                [&] { return dataset(path).distributions.resampled(shape.wavelengths_nm()); });
}

}  // namespace specshade
