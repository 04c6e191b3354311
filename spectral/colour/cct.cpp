#include "spectral/colour/cct.hpp"

#include <cmath>

#include "spectral/blackbody.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

constexpr double kMinKelvin = 1000.0;
constexpr double kMaxKelvin = 100000.0;

Eigen::Vector2d XYZ_to_uv_1960(const Eigen::Vector3d& XYZ) {
  const double d = XYZ.x() + 15.0 * XYZ.y() + 3.0 * XYZ.z();
  if (!(d > 0.0)) return {0.0, 0.0};
  return {4.0 * XYZ.x() / d, 6.0 * XYZ.y() / d};  // CIE 1960 UCS
}

Eigen::Vector3d emissive_XYZ(const MultiSpectralDistributions& cmfs, const std::vector<double>& power) {
  const Eigen::Map<const Eigen::VectorXd> p(power.data(), static_cast<Eigen::Index>(power.size()));
  return cmfs.values().transpose() * p;
}

}  // namespace

Eigen::Vector2d planckian_uv(double temperature_K, Observer observer) {
  const auto& cmfs = cmfs_XYZ(observer);
  std::vector<double> power(cmfs.size());
  for (std::size_t i = 0; i < power.size(); ++i) power[i] = planck_law(cmfs.wavelengths_nm()[i], temperature_K);
  return XYZ_to_uv_1960(emissive_XYZ(cmfs, power));
}

CorrelatedColourTemperature xy_to_CCT(const Eigen::Vector2d& xy, Observer observer) {
  if (!xy.allFinite()) throw InvalidArgument("CCT: non-finite chromaticity");
  const double d = -2.0 * xy.x() + 12.0 * xy.y() + 3.0;
  if (!(d > 0.0)) throw InvalidArgument("CCT: chromaticity outside the diagram");
  const Eigen::Vector2d uv{4.0 * xy.x() / d, 6.0 * xy.y() / d};
  // Distance to the locus as a function of t = ln T: coarse scan, then golden section.
  auto distance = [&](double t) { return (planckian_uv(std::exp(t), observer) - uv).norm(); };
  const double lo = std::log(kMinKelvin), hi = std::log(kMaxKelvin);
  constexpr int kScan = 64;
  int best = 0;
  double best_d = distance(lo);
  for (int i = 1; i <= kScan; ++i) {
    const double di = distance(lo + (hi - lo) * i / kScan);
    if (di < best_d) best_d = di, best = i;
  }
  double a = lo + (hi - lo) * std::max(best - 1, 0) / kScan;
  double b = lo + (hi - lo) * std::min(best + 1, kScan) / kScan;
  const double g = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - g * (b - a), e = a + g * (b - a);
  double fc = distance(c), fe = distance(e);
  while (b - a > 1e-10) {
    if (fc < fe) b = e, e = c, fe = fc, c = b - g * (b - a), fc = distance(c);
    else a = c, c = e, fc = fe, e = a + g * (b - a), fe = distance(e);
  }
  const double t = 0.5 * (a + b);
  const double cct = std::exp(t);
  // Sign of Duv: above the locus (towards green, larger v) is positive (ANSI C78.377).
  const Eigen::Vector2d on_locus = planckian_uv(cct, observer);
  const Eigen::Vector2d tangent = planckian_uv(cct * 1.0001, observer) - planckian_uv(cct / 1.0001, observer);
  const Eigen::Vector2d offset = uv - on_locus;
  const double cross = tangent.x() * offset.y() - tangent.y() * offset.x();
  // The locus runs towards smaller u (bluer) as T grows, so "above" is cross < 0.
  const double duv = (cross < 0 ? 1.0 : -1.0) * offset.norm();
  return {cct, duv};
}

CorrelatedColourTemperature sd_to_CCT(const SpectralDistribution& sd, Observer observer) {
  const auto& cmfs = cmfs_XYZ(observer);
  const Eigen::Vector3d XYZ = emissive_XYZ(cmfs, sd.sample(cmfs.wavelengths_nm()));
  const double sum = XYZ.sum();
  if (!(sum > 0.0)) throw InvalidArgument("CCT: spectrum '" + sd.name() + "' has no positive tristimulus values");
  return xy_to_CCT({XYZ.x() / sum, XYZ.y() / sum}, observer);
}

}  // namespace specshade
