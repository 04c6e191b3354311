#include "report/svg_plot.hpp"

#include "report/nice_numbers.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>
#include <limits>
#include <utility>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

// matplotlib's "tab10" colours (the Tableau 10 palette).
constexpr std::array<const char*, 10> kTab10 = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                                "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

// Coordinates to 1/100 of a user unit.
std::string number(double value) { return fmt::format("{:.2f}", value); }

std::string tick_text(double value) {
  if (std::abs(value) < 1e-12) value = 0.0;  // -0 and rounding residue of the tick loop
  return fmt::format("{:.6g}", value);
}

struct Axis {
  double lo = 0.0;
  double hi = 1.0;
  bool log = false;
  std::vector<double> ticks;

  // Position of v in [0, 1] along the axis (outside for values outside the range).
  double fraction(double v) const {
    if (log) return (std::log10(v) - std::log10(lo)) / (std::log10(hi) - std::log10(lo));
    return (v - lo) / (hi - lo);
  }
  bool drawable(double v) const { return std::isfinite(v) && (!log || v > 0.0); }
};

void check_range(const SvgRange& range, bool log, const char* which) {
  if (!(std::isfinite(range.min) && std::isfinite(range.max) && range.min < range.max))
    throw InvalidArgument(std::string("SVG plot: the ") + which + " range must be finite with min < max");
  if (log && range.min <= 0.0)
    throw InvalidArgument(std::string("SVG plot: the ") + which + " range of a log axis must be > 0");
}

// An axis over the data values (the drawable ones) or the given range.
Axis make_axis(const std::vector<double>& data, const std::optional<SvgRange>& range, bool log, const char* which) {
  Axis axis;
  axis.log = log;
  constexpr int kTargetTicks = 6;
  if (range) {
    check_range(*range, log, which);
    axis.lo = range->min;
    axis.hi = range->max;
  } else {
    double lo = std::numeric_limits<double>::infinity();
    double hi = -lo;
    for (double v : data)
      if (axis.drawable(v) && std::abs(v) < 1e300) {
        lo = std::min(lo, v);
        hi = std::max(hi, v);
      }
    if (lo > hi) {  // nothing to draw
      lo = log ? 1.0 : 0.0;
      hi = log ? 10.0 : 1.0;
    }
    if (log) {
      lo = std::pow(10.0, std::floor(std::log10(lo)));
      hi = std::pow(10.0, std::ceil(std::log10(hi)));
      if (hi <= lo) hi = lo * 10.0;
    } else {
      if (hi - lo < 1e-12 * std::max(1.0, std::abs(lo))) {
        lo -= std::max(0.5, std::abs(lo) * 0.1);
        hi += std::max(0.5, std::abs(hi) * 0.1);
      }
      const double step = nice_number(nice_number(hi - lo, false) / (kTargetTicks - 1), true);
      lo = std::floor(lo / step) * step;
      hi = std::ceil(hi / step) * step;
    }
    axis.lo = lo;
    axis.hi = hi;
  }
  const double eps = 1e-9;
  if (log) {
    const double decades = std::log10(axis.hi) - std::log10(axis.lo);
    const int every = std::max(1, static_cast<int>(std::ceil(decades / 8.0)));
    const bool minor = decades <= 2.0 + eps;
    const int first = static_cast<int>(std::floor(std::log10(axis.lo)));
    const int last = static_cast<int>(std::ceil(std::log10(axis.hi)));
    for (int e = first; e <= last; ++e) {
      const double decade = std::pow(10.0, e);
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && !minor) continue;
        if (m == 1.0 && (e - first) % every != 0) continue;
        const double v = m * decade;
        if (v >= axis.lo * (1 - eps) && v <= axis.hi * (1 + eps)) axis.ticks.push_back(v);
      }
    }
    if (axis.ticks.empty()) axis.ticks = {axis.lo, axis.hi};
  } else {
    const double step = nice_number(nice_number(axis.hi - axis.lo, false) / (kTargetTicks - 1), true);
    const double start = std::ceil(axis.lo / step - eps);
    for (double k = start; k * step <= axis.hi + eps * step && axis.ticks.size() < 100; k += 1.0)
      axis.ticks.push_back(k * step);
  }
  return axis;
}

void check_aspect(const SvgAxes& axes) {
  if (axes.equal_aspect && (axes.log_x || axes.log_y))
    throw InvalidArgument("SVG plot: equal aspect needs linear axes");
}

void check_size(int width, int height) {
  if (width < 160 || width > 4096 || height < 160 || height > 4096)
    throw InvalidArgument("SVG plot: width and height must be 160..4096, not " + std::to_string(width) + " x " +
                          std::to_string(height));
}

struct LegendEntry {
  std::string name;
  std::string colour;
  std::string dash;    // SVG stroke-dasharray, empty: solid
  double width = 1.8;  // stroke width
};

std::string dash_attribute(const std::string& dash) {
  return dash.empty() ? std::string() : " stroke-dasharray=\"" + dash + "\"";
}

// Line styles by series index: solid, then dashed and dotted patterns, and each series drawn
// thinner than the one before (series_width), so that a curve drawn over an identical one
// (Schlick and Schlick-RGB in the atlas) leaves the one below visible around and between its
// dashes.
const std::string& series_dash(std::size_t k) {
  static const std::array<std::string, 4> dashes = {"", "7 4", "2 3", "10 3 2 3"};
  return dashes[k % dashes.size()];
}

double series_width(std::size_t k, std::size_t count) {
  return 1.5 + 0.6 * static_cast<double>(count - 1 - std::min(k, count - 1));
}

// Width of the legend column for these names at 12 px sans-serif (about 7 px a character).
int legend_width(const std::vector<LegendEntry>& entries) {
  std::size_t longest = 0;
  for (const auto& entry : entries) longest = std::max(longest, entry.name.size());
  return entries.empty() ? 0 : static_cast<int>(48 + 7 * std::min<std::size_t>(longest, 48));
}

// The frame of a chart: margins, axes, labels; data go into a nested, clipping <svg>.
class Chart {
 public:
  // legend_width > 0 widens the image by that much on the right, for a legend beside the plot.
  // equal_aspect shrinks the plot area (and the image) in one direction so that a unit is as
  // long on both axes.
  Chart(int width, int height, const std::string& title, Axis x, Axis y, int legend_width = 0,
        bool equal_aspect = false)
      : width_(width + legend_width), height_(height), x_(std::move(x)), y_(std::move(y)) {
    top_ = title.empty() ? 16 : 40;
    right_ += legend_width;
    plot_w_ = width_ - left_ - right_;
    plot_h_ = height_ - top_ - bottom_;
    if (equal_aspect) {
      const double px_per_unit = std::min(plot_w_ / (x_.hi - x_.lo), plot_h_ / (y_.hi - y_.lo));
      const int w = std::max(1, static_cast<int>(std::lround(px_per_unit * (x_.hi - x_.lo))));
      const int h = std::max(1, static_cast<int>(std::lround(px_per_unit * (y_.hi - y_.lo))));
      width_ -= plot_w_ - w;
      height_ -= plot_h_ - h;
      plot_w_ = w;
      plot_h_ = h;
    }
    out_ += "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + std::to_string(width_) + " " +
            std::to_string(height_) + "\" width=\"" + std::to_string(width_) + "\" height=\"" +
            std::to_string(height_) + "\" font-family=\"sans-serif\" font-size=\"12\">\n";
    out_ += "<rect width=\"" + std::to_string(width_) + "\" height=\"" + std::to_string(height_) +
            "\" fill=\"#ffffff\"/>\n";
    if (!title.empty())
      out_ += "<text x=\"" + number(width_ / 2.0) + "\" y=\"24\" text-anchor=\"middle\" font-size=\"15\" " +
              "font-weight=\"bold\">" + xml_escape(title) + "</text>\n";
  }

  // Local coordinates inside the plot area.
  double px(double v) const { return x_.fraction(v) * plot_w_; }
  double py(double v) const { return (1.0 - y_.fraction(v)) * plot_h_; }
  int plot_width() const { return plot_w_; }
  int plot_height() const { return plot_h_; }
  const Axis& x_axis() const { return x_; }
  const Axis& y_axis() const { return y_; }

  void axes(const std::string& x_label, const std::string& y_label) {
    out_ += "<g stroke=\"#dddddd\" stroke-width=\"1\">\n";
    for (double t : x_.ticks) {
      const std::string x = number(left_ + px(t));
      out_ += "<line x1=\"" + x + "\" y1=\"" + std::to_string(top_) + "\" x2=\"" + x + "\" y2=\"" +
              std::to_string(top_ + plot_h_) + "\"/>\n";
    }
    for (double t : y_.ticks) {
      const std::string y = number(top_ + py(t));
      out_ += "<line x1=\"" + std::to_string(left_) + "\" y1=\"" + y + "\" x2=\"" + std::to_string(left_ + plot_w_) +
              "\" y2=\"" + y + "\"/>\n";
    }
    out_ += "</g>\n";
    out_ += "<g stroke=\"#333333\" stroke-width=\"1\">\n";
    for (double t : x_.ticks) {
      const std::string x = number(left_ + px(t));
      out_ += "<line x1=\"" + x + "\" y1=\"" + std::to_string(top_ + plot_h_) + "\" x2=\"" + x + "\" y2=\"" +
              std::to_string(top_ + plot_h_ + 5) + "\"/>\n";
    }
    for (double t : y_.ticks) {
      const std::string y = number(top_ + py(t));
      out_ += "<line x1=\"" + std::to_string(left_ - 5) + "\" y1=\"" + y + "\" x2=\"" + std::to_string(left_) +
              "\" y2=\"" + y + "\"/>\n";
    }
    out_ += "</g>\n<g fill=\"#222222\">\n";
    for (double t : x_.ticks)
      out_ += "<text x=\"" + number(left_ + px(t)) + "\" y=\"" + std::to_string(top_ + plot_h_ + 18) +
              "\" text-anchor=\"middle\">" + xml_escape(tick_text(t)) + "</text>\n";
    for (double t : y_.ticks)
      out_ += "<text x=\"" + std::to_string(left_ - 8) + "\" y=\"" + number(top_ + py(t) + 4.0) +
              "\" text-anchor=\"end\">" + xml_escape(tick_text(t)) + "</text>\n";
    if (!x_label.empty())
      out_ += "<text x=\"" + number(left_ + plot_w_ / 2.0) + "\" y=\"" + std::to_string(height_ - 10) +
              "\" text-anchor=\"middle\">" + xml_escape(x_label) + "</text>\n";
    if (!y_label.empty())
      out_ += "<text transform=\"translate(16 " + number(top_ + plot_h_ / 2.0) +
              ") rotate(-90)\" text-anchor=\"middle\">" + xml_escape(y_label) + "</text>\n";
    out_ += "</g>\n";
  }

  void begin_data() {
    out_ += "<svg x=\"" + std::to_string(left_) + "\" y=\"" + std::to_string(top_) + "\" width=\"" +
            std::to_string(plot_w_) + "\" height=\"" + std::to_string(plot_h_) + "\" viewBox=\"0 0 " +
            std::to_string(plot_w_) + " " + std::to_string(plot_h_) + "\" overflow=\"hidden\">\n";
  }
  void end_data() { out_ += "</svg>\n"; }

  void raw(const std::string& text) { out_ += text; }

  // The legend in the margin right of the plot (Chart's legend_width), clear of the data.
  void legend(const std::vector<LegendEntry>& entries) {
    if (entries.empty()) return;
    const double x0 = left_ + plot_w_ + 12.0;
    const double y0 = static_cast<double>(top_);
    out_ += "<g class=\"legend\">\n";
    for (std::size_t i = 0; i < entries.size(); ++i) {
      const double y = y0 + 9.0 + 18.0 * static_cast<double>(i);
      out_ += "<line x1=\"" + number(x0) + "\" y1=\"" + number(y) + "\" x2=\"" + number(x0 + 24) + "\" y2=\"" +
              number(y) + "\" stroke=\"" + xml_escape(entries[i].colour) + "\" stroke-width=\"" + number(entries[i].width) +
              "\"" + dash_attribute(entries[i].dash) + "/>\n";
      out_ += "<text x=\"" + number(x0 + 30) + "\" y=\"" + number(y + 4) + "\">" + xml_escape(entries[i].name) +
              "</text>\n";
    }
    out_ += "</g>\n";
  }

  std::string finish() {
    out_ += "<rect x=\"" + std::to_string(left_) + "\" y=\"" + std::to_string(top_) + "\" width=\"" +
            std::to_string(plot_w_) + "\" height=\"" + std::to_string(plot_h_) +
            "\" fill=\"none\" stroke=\"#333333\"/>\n</svg>\n";
    return std::move(out_);
  }

 private:
  int width_;
  int height_;
  Axis x_;
  Axis y_;
  int left_ = 72;
  int right_ = 24;
  int top_ = 40;
  int bottom_ = 52;
  int plot_w_ = 0;
  int plot_h_ = 0;
  std::string out_;
};

std::string polyline(const std::vector<std::pair<double, double>>& points, const std::string& colour,
                     const std::string& extra = "", double width = 1.8) {
  if (points.size() == 1)
    return "<circle cx=\"" + number(points[0].first) + "\" cy=\"" + number(points[0].second) +
           "\" r=\"2.5\" fill=\"" + xml_escape(colour) + "\"/>\n";
  std::string out = "<polyline fill=\"none\" stroke=\"" + xml_escape(colour) + "\" stroke-width=\"" + number(width) + "\"" + extra +
                    " points=\"";
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out += ' ';
    out += number(points[i].first) + "," + number(points[i].second);
  }
  return out + "\"/>\n";
}

// Pixel coordinates are kept within +-1e6 of the plot so that far-off data stay finite and
// clip correctly.
double clamp_px(double v) { return std::clamp(v, -1e6, 1e6); }

}  // namespace

std::string xml_escape(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string svg_histogram(std::span<const double> values, int bins, double max_value, const SvgPlotStyle& style) {
  check_size(style.width, style.height);
  if (bins < 1 || bins > 10000) throw InvalidArgument("svg_histogram: bins must be 1..10000");
  if (!(std::isfinite(max_value) && max_value > 0.0))
    throw InvalidArgument("svg_histogram: the maximum value must be finite and > 0");
  std::vector<double> counts(static_cast<std::size_t>(bins), 0.0);
  std::size_t above = 0;
  std::size_t below = 0;
  const double bin_width = max_value / bins;
  for (double v : values) {
    if (std::isnan(v)) continue;
    if (v > max_value) ++above;
    if (v < 0.0) ++below;
    const double position = std::clamp(v / bin_width, 0.0, static_cast<double>(bins - 1));
    counts[static_cast<std::size_t>(position)] += 1.0;
  }
  const double highest = *std::max_element(counts.begin(), counts.end());
  std::optional<SvgRange> y_range;
  if (style.log_y) y_range = SvgRange{1.0, std::pow(10.0, std::ceil(std::log10(std::max(highest, 1.0)) + 1e-12))};
  if (style.log_y && y_range->max <= 1.0) y_range->max = 10.0;
  std::vector<double> y_data = {0.0, std::max(highest, 1.0)};
  Chart chart(style.width, style.height, style.title, make_axis({}, SvgRange{0.0, max_value}, false, "x"),
              make_axis(y_data, y_range, style.log_y, "y"));
  std::string x_label = style.x_label;
  if (above > 0) x_label += " (last bin: " + std::to_string(above) + " values > " + tick_text(max_value) + ")";
  if (below > 0) x_label += " (first bin: " + std::to_string(below) + " values < 0)";
  chart.axes(x_label, style.y_label);
  chart.begin_data();
  std::string bars = "<g fill=\"" + xml_escape(style.colour) + "\">\n";
  for (int i = 0; i < bins; ++i) {
    const double count = counts[static_cast<std::size_t>(i)];
    if (count <= 0.0) continue;
    const double x0 = chart.px(i * bin_width);
    const double x1 = chart.px((i + 1) * bin_width);
    const double y = clamp_px(chart.py(count));
    const double bottom = static_cast<double>(chart.plot_height());
    bars += "<rect x=\"" + number(x0) + "\" y=\"" + number(y) + "\" width=\"" + number(std::max(x1 - x0, 0.5)) +
            "\" height=\"" + number(std::max(bottom - y, 0.0)) + "\"/>\n";
  }
  chart.raw(bars + "</g>\n");
  chart.end_data();
  return chart.finish();
}

std::string svg_line_plot(const std::vector<SvgSeries>& series, const SvgAxes& axes) {
  check_size(axes.width, axes.height);
  check_aspect(axes);
  std::vector<double> xs;
  std::vector<double> ys;
  for (const SvgSeries& s : series) {
    if (s.x.size() != s.y.size())
      throw InvalidArgument("svg_line_plot: series '" + s.name + "' has " + std::to_string(s.x.size()) +
                            " x values and " + std::to_string(s.y.size()) + " y values");
    for (std::size_t i = 0; i < s.x.size(); ++i) {
      const bool ok_x = std::isfinite(s.x[i]) && (!axes.log_x || s.x[i] > 0.0);
      const bool ok_y = std::isfinite(s.y[i]) && (!axes.log_y || s.y[i] > 0.0);
      if (ok_x && ok_y) {
        xs.push_back(s.x[i]);
        ys.push_back(s.y[i]);
      }
    }
  }
  std::vector<LegendEntry> legend;
  for (std::size_t k = 0; k < series.size(); ++k)
    legend.push_back({series[k].name, series[k].colour.empty() ? kTab10[k % kTab10.size()] : series[k].colour,
                      axes.series_dashes.empty() ? series_dash(k) : axes.series_dashes[k % axes.series_dashes.size()],
                      axes.series_dashes.empty() ? series_width(k, series.size())
                      : axes.series_width > 0.0  ? axes.series_width
                                                 : 1.6});
  std::vector<LegendEntry> named = legend;
  std::erase_if(named, [](const LegendEntry& entry) { return entry.name.empty(); });
  if (!axes.legend) named.clear();
  Chart chart(axes.width, axes.height, axes.title, make_axis(xs, axes.x_range, axes.log_x, "x"),
              make_axis(ys, axes.y_range, axes.log_y, "y"), legend_width(named), axes.equal_aspect);
  chart.axes(axes.x_label, axes.y_label);
  chart.begin_data();
  for (std::size_t k = 0; k < series.size(); ++k) {
    const SvgSeries& s = series[k];
    const std::string& colour = legend[k].colour;
    std::string group = "<g class=\"series\">\n";
    if (!s.name.empty()) group += "<title>" + xml_escape(s.name) + "</title>\n";
    std::vector<std::pair<double, double>> run;
    for (std::size_t i = 0; i <= s.x.size(); ++i) {
      const bool ok = i < s.x.size() && chart.x_axis().drawable(s.x[i]) && chart.y_axis().drawable(s.y[i]);
      if (ok) {
        run.emplace_back(clamp_px(chart.px(s.x[i])), clamp_px(chart.py(s.y[i])));
      } else if (!run.empty()) {
        group += polyline(run, colour, dash_attribute(legend[k].dash), legend[k].width);
        run.clear();
      }
    }
    chart.raw(group + "</g>\n");
  }
  chart.end_data();
  chart.legend(named);
  return chart.finish();
}

struct LabelBox {
  double x0, y0, x1, y1;
  double overlap(const LabelBox& o) const {
    const double w = std::min(x1, o.x1) - std::max(x0, o.x0), h = std::min(y1, o.y1) - std::max(y0, o.y0);
    return w > 0 && h > 0 ? w * h : 0.0;
  }
};

// Point labels placed so that they do not overlap each other, the points or the plot's edge:
// each label takes the first of eight positions around its point (right, left, above, below
// and the diagonals) whose box (11 px text: 6.6 px a character, 13 px high) is free, then the
// same farther out (12 and 24 px, with a leader line to the point), else the position
// overlapping least. Greedy, in the order of the points.
// `obstacles` (plot pixels) are further places to keep labels off, e.g. lines under them.
// radii: of each point's dot.
std::string place_labels(const std::vector<const SvgPoint*>& points, const std::vector<double>& radii,
                         const Chart& chart, const std::vector<LabelBox>& obstacles = {}) {
  using Box = LabelBox;
  std::vector<Box> taken = obstacles;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const double x = clamp_px(chart.px(points[i]->x)), y = clamp_px(chart.py(points[i]->y)), r = radii[i] + 1.0;
    taken.push_back({x - r, y - r, x + r, y + r});
  }
  const double W = chart.plot_width(), H = chart.plot_height();
  std::string out;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const SvgPoint* p = points[i];
    if (p->label.empty()) continue;
    const double x = clamp_px(chart.px(p->x)), y = clamp_px(chart.py(p->y));
    const double w = 6.6 * static_cast<double>(p->label.size()), h = 13.0;
    // Offsets of the box's left and top edges from the point: beside it, then (where those
    // are taken) farther out, a free far place preferred to an overlapping near one.
    const std::array<std::pair<double, double>, 8> candidates = {
        std::pair{7.0, -h / 2}, {-7.0 - w, -h / 2}, {-w / 2, -6.0 - h}, {-w / 2, 6.0},
        {6.0, -4.0 - h},        {-6.0 - w, -4.0 - h}, {6.0, 4.0},       {-6.0 - w, 4.0}};
    Box best{};
    double best_cost = std::numeric_limits<double>::infinity(), best_reach = 0.0;
    for (const double reach : {0.0, 12.0, 24.0}) {
      for (const auto& [dx, dy] : candidates) {
        const double ox = dx + (dx > 0 ? reach : dx + w < 0 ? -reach : 0.0);
        const double oy = dy + (dy > 0 ? reach : dy + h < 0 ? -reach : 0.0);
        const Box box{x + ox, y + oy, x + ox + w, y + oy + h};
        double cost = reach;  // a small price for distance
        for (const Box& t : taken) cost += t.overlap(box);
        // Outside the plot (where the text would be cut) costs four times its area outside.
        cost += 4.0 * (w * h - Box{0, 0, W, H}.overlap(box));
        if (cost < best_cost) best_cost = cost, best = box, best_reach = reach;
      }
      if (best_cost <= reach) break;  // a free place at this distance
    }
    taken.push_back(best);
    if (best_reach > 0.0) {  // set apart from its point: a leader line from the dot's edge to the box's nearest edge
      const double lx = std::clamp(x, best.x0, best.x1), ly = std::clamp(y, best.y0, best.y1);
      const double length = std::hypot(lx - x, ly - y), edge = radii[i] + 1.0;
      if (length > edge) {
        const double sx = x + (lx - x) * edge / length, sy = y + (ly - y) * edge / length;
        out += "<line x1=\"" + number(sx) + "\" y1=\"" + number(sy) + "\" x2=\"" + number(lx) + "\" y2=\"" +
               number(ly) + "\" stroke=\"#999999\" stroke-width=\"0.7\"/>\n";
      }
    }
    out += "<text x=\"" + number(best.x0) + "\" y=\"" + number(best.y1 - 3.0) + "\" font-size=\"11\">" +
           xml_escape(p->label) + "</text>\n";
  }
  return out;
}

// Dots (each with a <title> of its label; radii: theirs) and their labels.
std::string draw_points(const std::vector<const SvgPoint*>& drawn, const std::vector<double>& radii,
                        const Chart& chart, const std::vector<LabelBox>& obstacles = {}) {
  std::string dots = "<g class=\"points\">\n";
  for (std::size_t i = 0; i < drawn.size(); ++i) {
    const SvgPoint* p = drawn[i];
    const double x = clamp_px(chart.px(p->x));
    const double y = clamp_px(chart.py(p->y));
    const std::string colour = p->colour.empty() ? kTab10[0] : p->colour;
    dots += "<circle cx=\"" + number(x) + "\" cy=\"" + number(y) + "\" r=\"" + number(radii[i]) + "\" fill=\"" +
            xml_escape(colour) + "\" stroke=\"#ffffff\" stroke-width=\"0.8\"" +
            (p->label.empty() ? "/>\n" : "><title>" + xml_escape(p->label) + "</title></circle>\n");
  }
  return dots + place_labels(drawn, radii, chart, obstacles) + "</g>\n";
}

std::string svg_scatter_plot(const std::vector<SvgPoint>& points, const SvgAxes& axes, bool pareto_front) {
  check_size(axes.width, axes.height);
  check_aspect(axes);
  std::vector<double> xs;
  std::vector<double> ys;
  std::vector<const SvgPoint*> drawn;
  for (const SvgPoint& p : points) {
    const bool ok_x = std::isfinite(p.x) && (!axes.log_x || p.x > 0.0);
    const bool ok_y = std::isfinite(p.y) && (!axes.log_y || p.y > 0.0);
    if (!ok_x || !ok_y) continue;
    xs.push_back(p.x);
    ys.push_back(p.y);
    drawn.push_back(&p);
  }
  Chart chart(axes.width, axes.height, axes.title, make_axis(xs, axes.x_range, axes.log_x, "x"),
              make_axis(ys, axes.y_range, axes.log_y, "y"), 0, axes.equal_aspect);
  chart.axes(axes.x_label, axes.y_label);
  chart.begin_data();
  if (pareto_front && !drawn.empty()) {
    std::vector<const SvgPoint*> sorted = drawn;
    std::sort(sorted.begin(), sorted.end(),
              [](const SvgPoint* a, const SvgPoint* b) { return a->x < b->x || (a->x == b->x && a->y < b->y); });
    std::vector<std::pair<double, double>> front;
    double best_y = std::numeric_limits<double>::infinity();
    for (const SvgPoint* p : sorted)
      if (p->y < best_y) {
        best_y = p->y;
        front.emplace_back(clamp_px(chart.px(p->x)), clamp_px(chart.py(p->y)));
      }
    chart.raw("<g class=\"pareto-front\">\n" + polyline(front, "#888888", " stroke-dasharray=\"5 4\"") + "</g>\n");
  }
  chart.raw(draw_points(drawn, std::vector<double>(drawn.size(), 4.0), chart));
  chart.end_data();
  return chart.finish();
}

std::string svg_diagram(const std::vector<SvgOutline>& outlines, const std::vector<SvgPoint>& points,
                        const std::vector<SvgPoint>& marks, const SvgAxes& axes) {
  check_size(axes.width, axes.height);
  check_aspect(axes);
  std::vector<double> xs;
  std::vector<double> ys;
  for (const SvgOutline& o : outlines) {
    if (o.x.size() != o.y.size())
      throw InvalidArgument("svg_diagram: outline '" + o.name + "' has " + std::to_string(o.x.size()) +
                            " x values and " + std::to_string(o.y.size()) + " y values");
    for (std::size_t i = 0; i < o.x.size(); ++i)
      if (std::isfinite(o.x[i]) && std::isfinite(o.y[i]) && (!axes.log_x || o.x[i] > 0.0) &&
          (!axes.log_y || o.y[i] > 0.0)) {
        xs.push_back(o.x[i]);
        ys.push_back(o.y[i]);
      }
  }
  std::vector<const SvgPoint*> drawn;
  std::vector<double> radii;
  for (const auto* list : {&points, &marks})
    for (const SvgPoint& p : *list) {
      if (!(std::isfinite(p.x) && (!axes.log_x || p.x > 0.0) && std::isfinite(p.y) && (!axes.log_y || p.y > 0.0)))
        continue;
      xs.push_back(p.x);
      ys.push_back(p.y);
      drawn.push_back(&p);
      radii.push_back(list == &points ? 4.0 : 2.5);
    }
  std::vector<LegendEntry> legend;
  if (axes.legend)
    for (const SvgOutline& o : outlines)
      if (!o.name.empty()) legend.push_back({o.name, o.stroke, o.dash, o.stroke_width});
  Chart chart(axes.width, axes.height, axes.title, make_axis(xs, axes.x_range, axes.log_x, "x"),
              make_axis(ys, axes.y_range, axes.log_y, "y"), legend_width(legend), axes.equal_aspect);
  chart.axes(axes.x_label, axes.y_label);
  chart.begin_data();
  // The outlines' lines, sampled every 4 px, as 3 px obstacles for the labels.
  std::vector<LabelBox> obstacles;
  for (const SvgOutline& o : outlines) {
    std::string shape = "<g class=\"outline\">\n";
    if (!o.name.empty()) shape += "<title>" + xml_escape(o.name) + "</title>\n";
    std::vector<std::pair<double, double>> run;
    const auto flush = [&](bool close) {
      if (run.size() >= 2) {
        shape += std::string(close ? "<polygon" : "<polyline") + " fill=\"" +
                 (close && !o.fill.empty() ? xml_escape(o.fill) : std::string("none")) + "\" stroke=\"" +
                 xml_escape(o.stroke) + "\" stroke-width=\"" + number(o.stroke_width) + "\"" + dash_attribute(o.dash) +
                 " points=\"";
        for (std::size_t i = 0; i < run.size(); ++i)
          shape += (i > 0 ? " " : "") + number(run[i].first) + "," + number(run[i].second);
        shape += "\"/>\n";
        std::vector<std::pair<double, double>> path = run;
        if (close) path.push_back(run.front());
        for (std::size_t i = 1; i < path.size(); ++i) {
          const auto [x0, y0] = path[i - 1];
          const auto [x1, y1] = path[i];
          const int steps = std::min(2000, 1 + static_cast<int>(std::hypot(x1 - x0, y1 - y0) / 4.0));
          for (int k = 0; k < steps; ++k) {
            const double t = static_cast<double>(k) / steps;
            const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
            obstacles.push_back({x - 1.5, y - 1.5, x + 1.5, y + 1.5});
          }
        }
      }
      run.clear();
    };
    bool broken = false;
    for (std::size_t i = 0; i < o.x.size(); ++i) {
      if (chart.x_axis().drawable(o.x[i]) && chart.y_axis().drawable(o.y[i])) {
        run.emplace_back(clamp_px(chart.px(o.x[i])), clamp_px(chart.py(o.y[i])));
      } else {
        broken = true;
        flush(false);
      }
    }
    flush(o.closed && !broken);
    chart.raw(shape + "</g>\n");
  }
  chart.raw(draw_points(drawn, radii, chart, obstacles));
  chart.end_data();
  chart.legend(legend);
  return chart.finish();
}

std::string svg_grid(const std::vector<std::string>& panels, int columns) {
  if (columns < 1) throw InvalidArgument("svg_grid: columns must be >= 1");
  // The size of a panel from its opening tag's width="W" height="H".
  const auto size_of = [](const std::string& panel) {
    const std::size_t end = panel.find('>');
    const auto attribute = [&](const std::string& name) {
      const std::size_t at = panel.find(" " + name + "=\"");
      if (panel.rfind("<svg", 0) != 0 || at == std::string::npos || at > end)
        throw InvalidArgument("svg_grid: a panel is not an <svg> element with width and height");
      return std::stoi(panel.substr(at + name.size() + 3));
    };
    return std::pair{attribute("width"), attribute("height")};
  };
  std::string body;
  int total_w = 0, y = 0;
  for (std::size_t row = 0; row < panels.size(); row += static_cast<std::size_t>(columns)) {
    int x = 0, row_h = 0;
    for (std::size_t i = row; i < std::min(panels.size(), row + static_cast<std::size_t>(columns)); ++i) {
      const auto [w, h] = size_of(panels[i]);
      // The panel nested at (x, y): "<svg" followed by its position.
      body += "<svg x=\"" + std::to_string(x) + "\" y=\"" + std::to_string(y) + "\"" + panels[i].substr(4);
      x += w;
      row_h = std::max(row_h, h);
    }
    total_w = std::max(total_w, x);
    y += row_h;
  }
  return "<svg xmlns=\"http://www.w3.org/2000/svg\" viewBox=\"0 0 " + std::to_string(total_w) + " " +
         std::to_string(y) + "\" width=\"" + std::to_string(total_w) + "\" height=\"" + std::to_string(y) +
         "\" font-family=\"sans-serif\" font-size=\"12\">\n<rect width=\"" + std::to_string(total_w) +
         "\" height=\"" + std::to_string(y) + "\" fill=\"#ffffff\"/>\n" + body + "</svg>\n";
}

}  // namespace specshade
