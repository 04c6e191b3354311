#pragma once
// Small dependency-free SVG 1.1 charts for reports (written here: Debian 12 packages no C++
// plotting library that writes SVG text without a GUI toolkit or a Python runtime): a histogram, line plots and a scatter
// plot (with an optional Pareto front, e.g. run time against error). Each function returns
// one complete <svg> element with a viewBox (so it scales with its container), axes with
// ticks and numeric labels, and XML-escaped text; it can be saved as an .svg file or put
// inline in HTML (HtmlReport::add_svg).
//
// Ticks: linear axes take "nice" steps of 1, 2 or 5 times a power of ten (P. S. Heckbert,
// "Nice numbers for graph labels", Graphics Gems, 1990); log axes tick at powers of ten (and
// at 2 and 5 times them when the range spans at most two decades). Data outside the plot
// area are clipped.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace specshade {

// Escapes & < > " ' as XML character entities (XML 1.0 sec. 2.4), so the text can go into
// element content and into attribute values.
std::string xml_escape(std::string_view text);

struct SvgRange {
  double min = 0.0;
  double max = 1.0;
};

struct SvgPlotStyle {
  int width = 640;  // size in CSS pixels (the viewBox); each 160..4096
  int height = 400;
  std::string title;
  std::string x_label = "value";
  std::string y_label = "count";
  std::string colour = "#3b528b";  // bar fill (any CSS colour)
  bool log_y = false;               // log-scaled counts (empty bins are not drawn)
};

// Histogram of values in `bins` equal bins over [0, max_value]. Values above max_value are
// counted in the last bin and values below 0 in the first (the x label says how many were
// put there); NaN is left out. Throws InvalidArgument unless 1 <= bins <= 10000 and max_value
// is finite and > 0, or for a bad size.
std::string svg_histogram(std::span<const double> values, int bins, double max_value,
                          const SvgPlotStyle& style = {});

struct SvgSeries {
  std::string name;    // in the legend
  std::string colour;  // any CSS colour; empty picks the next of matplotlib's "tab10" colours
  std::vector<double> x;
  std::vector<double> y;  // same length as x
};

struct SvgAxes {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::optional<SvgRange> x_range;  // nullopt: from the data, widened to the nearest ticks
  std::optional<SvgRange> y_range;
  bool log_x = false;  // on a log axis, values <= 0 cannot be drawn and are left out
  bool log_y = false;
  bool legend = true;  // line plots: a legend of the series' names (and line styles) right of the plot, the image
                       // widened by its width so that it never covers a curve
  int width = 640;     // each 160..4096
  int height = 400;
  bool equal_aspect = false;  // one unit as long on both axes (e.g. a chromaticity diagram): the plot area shrinks
                              // in one direction, the image with it; linear axes only
  // Line plots: the line styles. Empty: by the series' index k (solid, dashed, dotted,
  // dash-dot, each series thinner than the one before, so that identical curves stay
  // distinguishable). Else series k is dashed series_dashes[k % size] (SVG stroke-dasharray,
  // "" solid), every line series_width px wide (> 0; 0: 1.6).
  std::vector<std::string> series_dashes;
  double series_width = 0.0;
};

// One polyline per series (a non-finite point, or one <= 0 on a log axis, breaks the line;
// an isolated point is drawn as a dot). Throws InvalidArgument when x and y of a series
// differ in length, for a range with min >= max, non-finite, or <= 0 on a log axis, a bad
// size, or equal_aspect with a log axis.
std::string svg_line_plot(const std::vector<SvgSeries>& series, const SvgAxes& axes);

struct SvgPoint {
  double x = 0.0;
  double y = 0.0;
  std::string label;   // drawn beside the point; may be empty
  std::string colour;  // empty: the first tab10 colour
};

// Dots with their labels. With pareto_front, a dashed line joins the points no other point
// beats in both x and y (smaller is better in both: the lower-left frontier). Points that
// cannot be drawn (see svg_line_plot) are left out. Same errors as svg_line_plot.
std::string svg_scatter_plot(const std::vector<SvgPoint>& points, const SvgAxes& axes, bool pareto_front = false);

// A line drawn under the points of svg_diagram: a polyline, or with closed a polygon (the
// last point joined to the first), optionally filled. Named outlines get a legend entry.
struct SvgOutline {
  std::string name;  // legend entry and <title>; empty: none
  std::vector<double> x;
  std::vector<double> y;  // same length as x
  bool closed = false;
  std::string stroke = "#333333";
  std::string fill;  // empty: not filled
  double stroke_width = 1.2;
  std::string dash;  // SVG stroke-dasharray, empty: solid
};

// Outlines (in order, under the points), labelled points (dots as in svg_scatter_plot) and
// marks (smaller dots, e.g. ticks along a curve, labelled after the points) on shared axes
// (ranges from the data of all unless given). Labels are placed as in svg_scatter_plot and
// also kept off the outlines' lines where a free place exists. Errors as svg_line_plot.
std::string svg_diagram(const std::vector<SvgOutline>& outlines, const std::vector<SvgPoint>& points,
                        const std::vector<SvgPoint>& marks, const SvgAxes& axes);

// Complete <svg> elements of this file's functions, tiled into one <svg> in rows of
// `columns` panels (each row as high as its highest panel), e.g. a spectrum plot and a
// chromaticity diagram in one .svg file. Throws InvalidArgument for columns < 1 or a panel
// not made here (no width / height attribute).
std::string svg_grid(const std::vector<std::string>& panels, int columns);

}  // namespace specshade
