// report/chromaticity_diagram.hpp and the svg_plot pieces it adds: the loci's data, equal
// aspect, panels tiled into one SVG, and their errors.
#include <gtest/gtest.h>

#include <string>

#include "occurrences.hpp"
#include "report/chromaticity_diagram.hpp"
#include "report/svg_plot.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::count_of;
TEST(ChromaticityDiagram, SpectralLocusIsTheCIE1931ObserverAt1nm) {
  const auto locus = spectral_locus_xy();
  ASSERT_EQ(locus.size(), 471u);  // 360-830 nm
  EXPECT_EQ(locus.front().wavelength_nm, 360.0);
  EXPECT_EQ(locus.back().wavelength_nm, 830.0);
  // CIE 015:2018's table of the CIE 1931 2° spectral chromaticity coordinates (4 decimals):
  // 520 nm (0.0743, 0.8338), 700 nm (0.7347, 0.2653).
  const auto& at520 = locus[520 - 360];
  EXPECT_EQ(at520.wavelength_nm, 520.0);
  EXPECT_NEAR(at520.xy.x(), 0.0743, 5e-5);
  EXPECT_NEAR(at520.xy.y(), 0.8338, 5e-5);
  EXPECT_NEAR(locus[700 - 360].xy.x(), 0.7347, 5e-5);
  EXPECT_NEAR(locus[700 - 360].xy.y(), 0.2653, 5e-5);
}

TEST(ChromaticityDiagram, PlanckianLocusHoldsTheMarkedTemperaturesInOrder) {
  const auto locus = planckian_locus_xy(1000.0, 25000.0, 20);
  ASSERT_GE(locus.size(), 20u);
  EXPECT_EQ(locus.front().temperature_K, 1000.0);
  EXPECT_EQ(locus.back().temperature_K, 25000.0);
  bool has6500 = false;
  for (std::size_t i = 1; i < locus.size(); ++i) {
    EXPECT_LT(locus[i - 1].temperature_K, locus[i].temperature_K);
    has6500 = has6500 || locus[i].temperature_K == 6500.0;
  }
  EXPECT_TRUE(has6500);
  // x falls from red to blue along the locus (1000 K x ~ 0.65, 25000 K x ~ 0.25).
  EXPECT_GT(locus.front().xy.x(), 0.6);
  EXPECT_LT(locus.back().xy.x(), 0.26);
  EXPECT_THROW(planckian_locus_xy(500.0, 25000.0), InvalidArgument);
  EXPECT_THROW(planckian_locus_xy(1000.0, 25000.0, 1), InvalidArgument);
}

TEST(ChromaticityDiagram, UvCoordinatesAreCIE1976) {
  // D65 (0.3127, 0.3290) -> u'v' (0.1978, 0.4683): CIE 015:2018 §8.1 formulae by hand:
  // d = -2·0.3127 + 12·0.3290 + 3 = 6.3226; u' = 1.2508 / d, v' = 2.961 / d.
  const Eigen::Vector2d uv = diagram_coordinates({0.3127, 0.3290}, ChromaticityDiagram::CIE1976_uv);
  EXPECT_NEAR(uv.x(), 1.2508 / 6.3226, 1e-12);
  EXPECT_NEAR(uv.y(), 2.961 / 6.3226, 1e-12);
  EXPECT_EQ(diagram_coordinates({0.3, 0.4}, ChromaticityDiagram::CIE1931_xy), Eigen::Vector2d(0.3, 0.4));
}

TEST(ChromaticityDiagram, CoincidentSamplesShareOneDotAndTheWhiteIsApart) {
  std::vector<ChromaticitySample> samples = {
      {"grey_a", {0.3127, 0.3290}, ""}, {"grey_b", {0.3130, 0.3292}, ""}, {"red", {0.6, 0.32}, ""}};
  ChromaticityDiagramStyle style;
  style.white = ChromaticitySample{"D65 (white)", {0.3127, 0.3290}, ""};
  const std::string svg = svg_chromaticity_diagram(samples, ChromaticityDiagram::CIE1931_xy, style);
  EXPECT_EQ(count_of(svg, "<title>grey_a, grey_b</title>"), 1u);
  EXPECT_EQ(count_of(svg, "<title>red</title>"), 1u);
  EXPECT_EQ(count_of(svg, "<title>D65 (white)</title>"), 1u);
  EXPECT_EQ(count_of(svg, "\">spectral locus</text>"), 1u);    // legend
  EXPECT_EQ(count_of(svg, "\">Planckian locus</text>"), 1u);
  EXPECT_EQ(count_of(svg, "<polygon"), 1u);           // the locus, closed by the line of purples
}

TEST(SvgPlotEqualAspect, OneUnitIsAsLongOnBothAxes) {
  SvgAxes axes;
  axes.x_range = SvgRange{0.0, 2.0};
  axes.y_range = SvgRange{0.0, 1.0};
  axes.equal_aspect = true;
  axes.legend = false;
  const std::string svg = svg_line_plot({{"", "", {0.0, 2.0}, {0.0, 1.0}}}, axes);
  // The nested data area: width = 2 x height.
  const std::size_t at = svg.find("overflow=\"hidden\"");
  ASSERT_NE(at, std::string::npos);
  const std::size_t tag = svg.rfind("<svg", at);
  const std::string data = svg.substr(tag, at - tag);
  const int w = std::stoi(data.substr(data.find("width=\"") + 7));
  const int h = std::stoi(data.substr(data.find("height=\"") + 8));
  EXPECT_NEAR(w, 2 * h, 1);
  axes.log_x = true;
  axes.x_range = SvgRange{1.0, 10.0};
  EXPECT_THROW(svg_line_plot({}, axes), InvalidArgument);
}

TEST(SvgPlotGrid, TilesPanelsInRows) {
  SvgAxes axes;
  axes.width = 300;
  axes.height = 200;
  const std::string panel = svg_scatter_plot({{0.5, 0.5, "p", ""}}, axes);
  const std::string grid = svg_grid({panel, panel, panel}, 2);
  EXPECT_EQ(grid.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 600 400\"", 0), 0u) << grid.substr(0, 120);
  EXPECT_EQ(count_of(grid, "<svg x=\"300\" y=\"0\""), 1u);
  EXPECT_EQ(count_of(grid, "<svg x=\"0\" y=\"200\""), 1u);
  EXPECT_THROW(svg_grid({panel}, 0), InvalidArgument);
  EXPECT_THROW(svg_grid({"<g/>"}, 1), InvalidArgument);
}

}  // namespace
}  // namespace specshade
