#include "report/spectra_plot.hpp"

#include <algorithm>
#include <cmath>

#include "report/svg_plot.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {

namespace {

constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr const char* kDashes[] = {"", "6 3", "2 2", "9 3 2 3"};

// CIE 1931 2°, 360-830 nm at 1 nm: the CMFs' own table, by summation.
const SpectralShape kChromaticityShape{360.0, 830.0, 1.0};

TristimulusWeights chromaticity_weights(const SpectralDistribution* illuminant) {
  return tristimulus_weights(Observer::CIE1931_2deg, illuminant, TristimulusMethod::Integration, kChromaticityShape);
}

}  // namespace

std::string spectra_plot_colour(std::size_t k) { return kColours[k % 10]; }

std::string spectra_svg_plot(const MultiSpectralDistributions& samples, const std::vector<std::string>& labels,
                             bool emissive) {
  SvgAxes axes;
  axes.title = emissive ? "Relative spectral power distributions" : "Spectral reflectance";
  axes.x_label = "wavelength (nm)";
  axes.y_label = emissive ? "relative spectral power (peak = 1)" : "reflectance factor";
  const std::size_t n = samples.channel_count();
  axes.legend = n <= kSpectraPlotLegendMax;
  axes.width = 640;
  axes.height = axes.legend ? std::max(420, 110 + 18 * static_cast<int>(n)) : 420;
  // Colour k % 10 and, per round of ten, the next dash pattern.
  for (const char* dash : kDashes) axes.series_dashes.insert(axes.series_dashes.end(), 10, dash);
  axes.series_width = 1.6;
  std::vector<SvgSeries> series;
  double lo = 0.0, hi = 1.0;
  for (std::size_t k = 0; k < n; ++k) {
    SvgSeries s;
    s.name = labels[k];
    s.colour = spectra_plot_colour(k);
    s.x = samples.wavelengths_nm();
    const Eigen::VectorXd column = samples.values().col(static_cast<Eigen::Index>(k));
    s.y.assign(column.data(), column.data() + column.size());
    if (emissive) {
      const double peak = column.maxCoeff();
      if (peak > 0.0)
        for (double& v : s.y) v /= peak;
    }
    for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
    series.push_back(std::move(s));
  }
  axes.y_range = SvgRange{std::floor(lo * 10.0) / 10.0, std::ceil(hi * 10.0 - 1e-9) / 10.0};
  // The measured range, not widened to round numbers: the curves span the plot.
  const auto& wavelengths = samples.wavelengths_nm();
  if (wavelengths.size() >= 2) axes.x_range = SvgRange{wavelengths.front(), wavelengths.back()};
  return svg_line_plot(series, axes);
}

std::vector<ChromaticitySample> spectra_chromaticities(const MultiSpectralDistributions& samples,
                                                       const std::vector<std::string>& labels,
                                                       const std::optional<SpectralDistribution>& illuminant) {
  const TristimulusWeights weights = chromaticity_weights(illuminant ? &*illuminant : nullptr);
  const Eigen::Matrix3Xd XYZ = msds_to_XYZ(samples, weights);
  std::vector<ChromaticitySample> points;
  for (std::size_t k = 0; k < samples.channel_count(); ++k)
    points.push_back({labels[k], XYZ_to_xy(XYZ.col(static_cast<Eigen::Index>(k))), spectra_plot_colour(k)});
  return points;
}

ChromaticitySample illuminant_white(const SpectralDistribution& illuminant, const std::string& name) {
  const TristimulusWeights weights = chromaticity_weights(&illuminant);
  return {name + " (white)", XYZ_to_xy(sd_to_XYZ(SpectralDistribution::constant(1.0, kChromaticityShape), weights)),
          "#000000"};
}

}  // namespace specshade
