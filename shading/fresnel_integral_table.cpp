#include "shading/fresnel_integral_table.hpp"

#include <algorithm>
#include <cmath>

#include "shading/geometry.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// Cubic Lagrange interpolation in u on the uniform nodes (stencil of 4 around u, shifted at
// the ends so that it stays inside the table).
RGB interpolate(const std::vector<RGB>& nodes, int intervals, double u) {
  const double s = std::clamp(u, 0.0, 1.0) * intervals;
  const int i = std::clamp(static_cast<int>(s), 0, intervals - 1);
  const int first = std::clamp(i - 1, 0, std::max(0, intervals - 3));
  const double t = s - first;  // position relative to nodes first .. first + 3
  if (intervals < 3) {         // linear: not enough nodes for a cubic
    const double f = s - i;
    return (1.0 - f) * nodes[static_cast<std::size_t>(i)] + f * nodes[static_cast<std::size_t>(i + 1)];
  }
  const double w0 = -(t - 1) * (t - 2) * (t - 3) / 6.0;
  const double w1 = t * (t - 2) * (t - 3) / 2.0;
  const double w2 = -t * (t - 1) * (t - 3) / 2.0;
  const double w3 = t * (t - 1) * (t - 2) / 6.0;
  const auto f = static_cast<std::size_t>(first);
  return w0 * nodes[f] + w1 * nodes[f + 1] + w2 * nodes[f + 2] + w3 * nodes[f + 3];
}

}  // namespace

FresnelIntegralTable FresnelIntegralTable::build(const std::function<RGB(double)>& exact, double relative_tolerance,
                                                 int max_intervals) {
  if (!(relative_tolerance > 0.0) || !std::isfinite(relative_tolerance))
    throw InvalidArgument("Fresnel table tolerance must be positive and finite");
  FresnelIntegralTable table;
  auto G = [&](double u) {
    ++table.evaluations_;
    return exact(u * u);
  };
  table.intervals_ = 8;
  for (int i = 0; i <= table.intervals_; ++i) table.nodes_.push_back(G(static_cast<double>(i) / table.intervals_));
  for (;;) {
    double max_Y = 0;
    for (const RGB& v : table.nodes_) max_Y = std::max(max_Y, CIE_RGB_luminance(v));
    const double floor_Y = 1e-12 * max_Y;
    // Midpoints: checked now, and the new nodes if the table has to double.
    std::vector<RGB> midpoints;
    midpoints.reserve(static_cast<std::size_t>(table.intervals_));
    double worst = 0;
    for (int i = 0; i < table.intervals_; ++i) {
      const double u = (i + 0.5) / table.intervals_;
      const RGB g = G(u);
      const double error = (interpolate(table.nodes_, table.intervals_, u) - g).abs().maxCoeff();
      worst = std::max(worst, error / std::max(std::abs(CIE_RGB_luminance(g)), floor_Y > 0 ? floor_Y : 1e-300));
      midpoints.push_back(g);
    }
    table.achieved_relative_error_ = worst;
    if (worst <= relative_tolerance || 2 * table.intervals_ > max_intervals) break;
    std::vector<RGB> doubled;
    doubled.reserve(2 * table.nodes_.size());
    for (int i = 0; i < table.intervals_; ++i) {
      doubled.push_back(table.nodes_[static_cast<std::size_t>(i)]);
      doubled.push_back(midpoints[static_cast<std::size_t>(i)]);
    }
    doubled.push_back(table.nodes_.back());
    table.nodes_ = std::move(doubled);
    table.intervals_ *= 2;
  }
  return table;
}

RGB FresnelIntegralTable::operator()(double cos_theta) const {
  const double c = clamp_cosine(cos_theta);  // NaN counts as grazing, like the Fresnel terms
  return interpolate(nodes_, intervals_, std::sqrt(c));
}

}  // namespace specshade
