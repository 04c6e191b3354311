#include "report/chromaticity_diagram.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

#include "report/svg_plot.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/colour/cct.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// Wavelengths labelled on the spectral locus: spaced so that their labels do not crowd
// where the locus turns (below 460 nm and above 620 nm it barely moves). In u'v' the green
// end is compressed: fewer marks there.
constexpr std::array kMarkedWavelengths_xy_nm = {460.0, 480.0, 490.0, 500.0, 510.0, 520.0, 540.0,
                                                 560.0, 580.0, 600.0, 620.0, 700.0};
constexpr std::array kMarkedWavelengths_uv_nm = {460.0, 480.0, 490.0, 500.0, 520.0, 560.0, 580.0, 600.0, 620.0, 700.0};
constexpr std::array kMarkedTemperatures_K = {1000.0, 2000.0, 3000.0, 4000.0, 6500.0, 10000.0, 25000.0};

Eigen::Vector2d planckian_xy(double temperature_K) {
  return UCS_uv_to_xy(planckian_uv(temperature_K, Observer::CIE1931_2deg));
}

// "a, b, c" when short, else "a +N more".
std::string group_label(const std::vector<std::string>& labels) {
  std::string joined;
  for (const auto& label : labels) joined += (joined.empty() ? "" : ", ") + label;
  if (labels.size() <= 1 || joined.size() <= 32) return joined;
  return labels.front() + " +" + std::to_string(labels.size() - 1) + " more";
}

}  // namespace

Eigen::Vector2d diagram_coordinates(const Eigen::Vector2d& xy, ChromaticityDiagram diagram) {
  return diagram == ChromaticityDiagram::CIE1931_xy ? xy : xy_to_Luv_uv(xy);
}

std::vector<SpectralLocusPoint> spectral_locus_xy() {
  const MultiSpectralDistributions& cmfs = cmfs_XYZ(Observer::CIE1931_2deg);
  std::vector<SpectralLocusPoint> locus;
  for (std::size_t i = 0; i < cmfs.size(); ++i) {
    const Eigen::Vector3d XYZ = cmfs.values().row(static_cast<Eigen::Index>(i)).transpose();
    if (!(XYZ.sum() > 0.0)) continue;
    locus.push_back({cmfs.wavelengths_nm()[i], XYZ_to_xy(XYZ)});
  }
  return locus;
}

std::vector<PlanckianLocusPoint> planckian_locus_xy(double from_K, double to_K, int count) {
  if (!(from_K >= 1000.0 && from_K < to_K && to_K <= 100000.0) || count < 2)
    throw InvalidArgument(fmt::format(
        "planckian_locus_xy: need 1000 <= from < to <= 100000 K and at least 2 points, not {} to {} K with {}", from_K,
        to_K, count));
  std::vector<double> temperatures_K;
  const double from_mired = 1e6 / from_K, to_mired = 1e6 / to_K;
  for (int i = 0; i < count; ++i)
    temperatures_K.push_back(1e6 / (from_mired + (to_mired - from_mired) * i / (count - 1)));
  temperatures_K.front() = from_K;
  temperatures_K.back() = to_K;
  for (double t : kMarkedTemperatures_K)
    if (t > from_K && t < to_K) temperatures_K.push_back(t);
  std::sort(temperatures_K.begin(), temperatures_K.end());
  temperatures_K.erase(std::unique(temperatures_K.begin(), temperatures_K.end()), temperatures_K.end());
  std::vector<PlanckianLocusPoint> locus;
  for (double t : temperatures_K) locus.push_back({t, planckian_xy(t)});
  return locus;
}

std::string svg_chromaticity_diagram(const std::vector<ChromaticitySample>& samples, ChromaticityDiagram diagram,
                                     const ChromaticityDiagramStyle& style) {
  const bool xy = diagram == ChromaticityDiagram::CIE1931_xy;
  SvgAxes axes;
  axes.title = !style.title.empty() ? style.title
               : xy                 ? "CIE 1931 (x, y) chromaticity diagram, 2° observer"
                                    : "CIE 1976 UCS (u′, v′) diagram, 2° observer";
  axes.x_label = xy ? "x" : "u′";
  axes.y_label = xy ? "y" : "v′";
  axes.width = style.width;
  axes.height = style.height;
  axes.equal_aspect = true;
  // The spectral locus fits in [0, 0.75] x [0, 0.84] (xy) and [0, 0.63] x [0, 0.59] (u'v'),
  // the axes leave room for its labels; samples outside widen them to the next 0.1.
  SvgRange x_range{0.0, xy ? 0.8 : 0.7};
  SvgRange y_range{0.0, xy ? 0.9 : 0.65};

  std::vector<SvgOutline> outlines;
  SvgOutline spectral;
  spectral.name = "spectral locus";
  spectral.closed = true;
  spectral.fill = "#f3f3f3";
  spectral.stroke = "#222222";
  spectral.stroke_width = 1.4;
  std::vector<SvgPoint> marks;
  for (const auto& p : spectral_locus_xy()) {
    const Eigen::Vector2d c = diagram_coordinates(p.xy, diagram);
    spectral.x.push_back(c.x());
    spectral.y.push_back(c.y());
    const auto is = [&](const auto& marked) {
      return std::find(marked.begin(), marked.end(), p.wavelength_nm) != marked.end();
    };
    if (xy ? is(kMarkedWavelengths_xy_nm) : is(kMarkedWavelengths_uv_nm))
      marks.push_back({c.x(), c.y(), fmt::format("{:g}", p.wavelength_nm), "#222222"});
  }
  outlines.push_back(std::move(spectral));

  SvgOutline planckian;
  planckian.name = "Planckian locus";
  planckian.stroke = "#b5651d";
  planckian.stroke_width = 1.4;
  std::vector<SvgPoint> temperature_marks;
  for (const auto& p : planckian_locus_xy()) {
    const Eigen::Vector2d c = diagram_coordinates(p.xy, diagram);
    planckian.x.push_back(c.x());
    planckian.y.push_back(c.y());
    if (std::find(kMarkedTemperatures_K.begin(), kMarkedTemperatures_K.end(), p.temperature_K) !=
        kMarkedTemperatures_K.end())
      temperature_marks.push_back({c.x(), c.y(), fmt::format("{:g} K", p.temperature_K), "#b5651d"});
  }
  outlines.push_back(std::move(planckian));

  // The samples, coincident ones merged.
  std::vector<SvgPoint> points;
  std::vector<std::vector<std::string>> groups;
  for (const ChromaticitySample& s : samples) {
    if (!s.xy.allFinite()) continue;
    const Eigen::Vector2d c = diagram_coordinates(s.xy, diagram);
    if (!c.allFinite()) continue;
    x_range.min = std::min(x_range.min, std::floor(c.x() * 10.0) / 10.0);
    x_range.max = std::max(x_range.max, std::ceil(c.x() * 10.0) / 10.0);
    y_range.min = std::min(y_range.min, std::floor(c.y() * 10.0) / 10.0);
    y_range.max = std::max(y_range.max, std::ceil(c.y() * 10.0) / 10.0);
    std::size_t k = 0;
    while (k < points.size() && std::hypot(points[k].x - c.x(), points[k].y - c.y()) >= style.merge_distance) ++k;
    if (k == points.size()) {
      points.push_back({c.x(), c.y(), {}, s.colour});
      groups.emplace_back();
    }
    if (!s.label.empty()) groups[k].push_back(s.label);
  }
  for (std::size_t k = 0; k < points.size(); ++k) points[k].label = group_label(groups[k]);
  if (style.white && style.white->xy.allFinite()) {
    const Eigen::Vector2d c = diagram_coordinates(style.white->xy, diagram);
    points.push_back({c.x(), c.y(), style.white->label,
                      style.white->colour.empty() ? std::string("#000000") : style.white->colour});
  }
  // Marks after the points, so that the samples' labels take the best places: temperatures, then wavelengths.
  temperature_marks.insert(temperature_marks.end(), marks.begin(), marks.end());
  axes.x_range = x_range;
  axes.y_range = y_range;
  return svg_diagram(outlines, points, temperature_marks, axes);
}

}  // namespace specshade
