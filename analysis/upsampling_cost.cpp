#include "analysis/upsampling_cost.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "analysis/error_statistics.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/datasets.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_sets.hpp"
#include "spectral/upsampling/upsampling.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

namespace {

constexpr const char* kNarrowBandName = "RGB-LED-narrow";

// XYZ = W · R under a light, W · 1 at Y = 1, on the upsampling grid.
struct LightWeights {
  std::string name;
  Eigen::Matrix<double, 3, Eigen::Dynamic> weights;
  Eigen::Vector3d white_XYZ;

  Eigen::Vector3d Lab(const Eigen::VectorXd& reflectance) const {
    return XYZ_to_Lab(weights * reflectance, white_XYZ);
  }
};

LightWeights light_weights(const std::string& name, const SpectralDistribution& light) {
  const auto& nm = upsampling_space("srgb").wavelengths_nm;
  const MultiSpectralDistributions cmfs = cmfs_XYZ(Observer::CIE1931_2deg).resampled(nm);
  Eigen::Matrix<double, 3, Eigen::Dynamic> w(3, static_cast<Eigen::Index>(nm.size()));
  for (std::size_t i = 0; i < nm.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    w.col(row) = light(nm[i]) * cmfs.values().row(row).transpose();
  }
  w /= w.row(1).sum();
  return {name, w, w.rowwise().sum()};
}

Eigen::VectorXd on_grid(const SpectralDistribution& sd, const std::vector<double>& nm) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(nm.size()));
  for (std::size_t i = 0; i < nm.size(); ++i) v[static_cast<Eigen::Index>(i)] = sd(nm[i]);
  return v;
}

}  // namespace

std::vector<std::string> upsampling_cost_illuminant_names() {
  return {"D65",    "A",      "D50",    "F2",     "F11",     "LED-B1",   "LED-B2", "LED-B3",
          "LED-B4", "LED-B5", "LED-BH1", "LED-RGB1", "LED-V1", "LED-V2", kNarrowBandName};
}

SpectralDistribution narrow_band_rgb_led() {
  constexpr double kFwhm_nm = 20.0;
  const double sigma_nm = kFwhm_nm / (2.0 * std::sqrt(2.0 * std::log(2.0)));
  std::vector<double> nm, power;
  for (double w = 360.0; w <= 830.0; w += 1.0) {
    double p = 0;
    for (const double peak_nm : {455.0, 530.0, 625.0}) p += std::exp(-0.5 * std::pow((w - peak_nm) / sigma_nm, 2));
    nm.push_back(w);
    power.push_back(100.0 * p);
  }
  return SpectralDistribution(std::move(nm), std::move(power), kNarrowBandName, Interpolation::Linear, Extrapolation::Zero);
}

std::vector<UpsamplingCostRow> upsampling_cost(const std::vector<std::string>& sets) {
  const UpsamplingSpace& srgb = upsampling_space("srgb");
  std::vector<LightWeights> lights;
  for (const auto& name : upsampling_cost_illuminant_names())
    lights.push_back(light_weights(name, name == kNarrowBandName ? narrow_band_rgb_led() : illuminant(name)));
  const std::vector<UpsamplingMethod> methods{UpsamplingMethod::Jakob2019, UpsamplingMethod::Mallett2019,
                                              UpsamplingMethod::Smits1999};
  std::vector<UpsamplingCostRow> rows;
  for (const auto& set : sets) {
    const auto path = builtin_sample_set_path(set);
    const auto& samples = dataset(path ? *path : set).distributions;
    // The measured spectra on the grid, and the sRGB an asset would hold.
    std::vector<Eigen::VectorXd> measured;
    std::vector<Eigen::Vector3d> rgb;
    std::size_t clipped = 0;
    for (std::size_t c = 0; c < samples.channel_count(); ++c) {
      measured.push_back(on_grid(samples.channel(c), srgb.wavelengths_nm));
      const Eigen::Vector3d exact = srgb.RGB_of_reflectance(measured.back());
      const Eigen::Vector3d inside = exact.cwiseMax(0.0).cwiseMin(1.0);
      clipped += inside != exact ? 1 : 0;
      rgb.push_back(inside);
    }
    for (const UpsamplingMethod method : methods) {
      std::vector<Eigen::VectorXd> upsampled;
      for (const auto& c : rgb) upsampled.push_back(on_grid(rgb_to_spectrum(c, "srgb", method), srgb.wavelengths_nm));
      for (const LightWeights& light : lights) {
        std::vector<double> dE;
        for (std::size_t i = 0; i < measured.size(); ++i)
          dE.push_back(delta_E_CIE2000(light.Lab(measured[i]), light.Lab(upsampled[i])));
        const ErrorStatistics s = error_statistics(dE);
        rows.push_back({set, to_string(method), light.name, measured.size(), clipped, s.mean, s.p95, s.max});
      }
    }
  }
  return rows;
}

std::string to_csv(const std::vector<UpsamplingCostRow>& rows) {
  std::string out = "set,method,illuminant,samples,clipped,dE00_mean,dE00_p95,dE00_max\n";
  for (const auto& r : rows)
    out += fmt::format("{},{},{},{},{},{:.10g},{:.10g},{:.10g}\n", r.set, r.method, r.illuminant, r.samples, r.clipped,
                       r.dE00_mean, r.dE00_p95, r.dE00_max);
  return out;
}

}  // namespace specshade
