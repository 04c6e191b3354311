#pragma once
// Chromaticity diagrams as SVG (report/svg_plot.hpp): the CIE 1931 (x, y) diagram, with
// x = X / (X + Y + Z), y = Y / (X + Y + Z) (CIE 015:2018 §7.3), and the CIE 1976 uniform
// chromaticity scale diagram (u', v'), u' = 4X / (X + 15Y + 3Z), v' = 9Y / (X + 15Y + 3Z)
// (CIE 015:2018 §8.1), both drawn with equal scales on their axes. Each shows
//   - the spectral locus: the chromaticities of the monochromatic stimuli, 360-830 nm at
//     1 nm from the CIE 1931 2° colour-matching functions, closed by the line of purples
//     (the straight line from 830 nm back to 360 nm), with a few wavelengths marked;
//   - the Planckian locus, 1000 K to 25000 K (planckian_uv of spectral/colour/cct.hpp: Planck's
//     law with CIE 015's c2 = 1.4388e-2 m·K, integrated with the same CMFs), with 1000, 2000,
//     3000, 4000, 6500, 10000 and 25000 K marked;
//   - the samples, as labelled dots.
// Samples are given by their CIE 1931 xy; u'v' comes from xy by xy_to_Luv_uv.

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

namespace specshade {

enum class ChromaticityDiagram {
  CIE1931_xy,  // CIE 1931 (x, y)
  CIE1976_uv,  // CIE 1976 UCS (u', v')
};

// Coordinates of a CIE 1931 chromaticity in the diagram: xy itself or its (u', v').
Eigen::Vector2d diagram_coordinates(const Eigen::Vector2d& xy, ChromaticityDiagram diagram);

struct SpectralLocusPoint {
  double wavelength_nm;
  Eigen::Vector2d xy;
};
// The spectral locus of the CIE 1931 2° observer, 360-830 nm at 1 nm (wavelengths where
// x̄ + ȳ + z̄ = 0 left out), in wavelength order.
std::vector<SpectralLocusPoint> spectral_locus_xy();

struct PlanckianLocusPoint {
  double temperature_K;
  Eigen::Vector2d xy;
};
// The Planckian locus from from_K to to_K (1000 <= from_K < to_K <= 100000), count >= 2 points
// evenly spaced in reciprocal temperature (mired), so that they are about evenly spaced along
// the curve, plus the given marked temperatures inside the range, in decreasing mired order
// (increasing temperature). Throws InvalidArgument otherwise.
std::vector<PlanckianLocusPoint> planckian_locus_xy(double from_K = 1000.0, double to_K = 25000.0, int count = 160);

struct ChromaticitySample {
  std::string label;
  Eigen::Vector2d xy;  // CIE 1931
  std::string colour;  // CSS colour of the dot; empty: the first tab10 colour
};

struct ChromaticityDiagramStyle {
  int width = 640;  // the image before equal scaling shrinks it in one direction (160..4096)
  int height = 700;
  std::string title;  // empty: the diagram's name
  // Samples closer than this (in the diagram's own units) to an earlier one share its dot
  // and one label ("a, b, c" or "a +5 more"), so that a chart's greys stay readable.
  double merge_distance = 0.004;
  // The adopted white (e.g. the illuminant of reflective samples): a black dot drawn over
  // the samples and never merged with them.
  std::optional<ChromaticitySample> white;
};

// One complete <svg> element. Samples outside the usual range widen the axes. Non-finite
// chromaticities are left out.
std::string svg_chromaticity_diagram(const std::vector<ChromaticitySample>& samples, ChromaticityDiagram diagram,
                                     const ChromaticityDiagramStyle& style = {});

}  // namespace specshade
