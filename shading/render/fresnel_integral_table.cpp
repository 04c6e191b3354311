#include "shading/render/fresnel_integral_table.hpp"

#include <algorithm>
#include <cmath>

#include "shading/models/geometry.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {

namespace {

using Values = FresnelIntegralTable::Values;

Values cubic_interpolation(const std::vector<Values>& nodes, int intervals, double u) {
  const FresnelIntegralTable::Stencil st = FresnelIntegralTable::stencil(intervals, u);
  Values v = st.w[0] * nodes[st.first];
  for (int j = 1; j < st.count; ++j) v += st.w[j] * nodes[st.first + static_cast<std::size_t>(j)];
  return v;
}

// Doubles a table of f on [0, 1] (nodes at x_i = i / intervals, all outputs per node) until at
// every interval midpoint the interpolation midpoint(nodes, intervals, i) is within
// tolerance × Y_k of f for every output k (Y_k the luminance of f, floored at 1e-12 of its
// largest node luminance), or until doubling would pass max_intervals. Each doubling calls f
// at the midpoints, which become the new nodes. Returns the largest error ratio of the last
// check.
template <class Midpoint>
double refine_by_doubling(std::vector<Values>& nodes, int& intervals, const std::function<Values(double)>& f,
                          const Midpoint& midpoint, double tolerance, int max_intervals) {
  const Eigen::RowVector3d luminance = CIE1931_RGB_luminance();
  for (;;) {
    Eigen::RowVectorXd max_Y = Eigen::RowVectorXd::Zero(nodes.front().cols());
    for (const Values& v : nodes) max_Y = max_Y.cwiseMax((luminance * v).cwiseAbs());
    const Eigen::RowVectorXd floor_Y = (1e-12 * max_Y).cwiseMax(1e-300);
    std::vector<Values> midpoints;  // checked now, and the new nodes if the table has to double
    midpoints.reserve(static_cast<std::size_t>(intervals));
    double worst = 0;
    for (int i = 0; i < intervals; ++i) {
      Values g = f((i + 0.5) / intervals);
      const Eigen::RowVectorXd error = (midpoint(nodes, intervals, i) - g).cwiseAbs().colwise().maxCoeff();
      const Eigen::RowVectorXd Y = (luminance * g).cwiseAbs().cwiseMax(floor_Y);
      worst = std::max(worst, error.cwiseQuotient(Y).maxCoeff());
      midpoints.push_back(std::move(g));
    }
    if (worst <= tolerance || 2 * intervals > max_intervals) return worst;
    std::vector<Values> doubled;
    doubled.reserve(2 * nodes.size());
    for (int i = 0; i < intervals; ++i) {
      doubled.push_back(std::move(nodes[static_cast<std::size_t>(i)]));
      doubled.push_back(std::move(midpoints[static_cast<std::size_t>(i)]));
    }
    doubled.push_back(std::move(nodes.back()));
    nodes = std::move(doubled);
    intervals *= 2;
  }
}

std::vector<Values> tabulate(const std::function<Values(double)>& f, int intervals) {
  std::vector<Values> nodes;
  for (int i = 0; i <= intervals; ++i) nodes.push_back(f(static_cast<double>(i) / intervals));
  return nodes;
}

}  // namespace

FresnelIntegralTable FresnelIntegralTable::build(const std::function<Values(double)>& exact, double relative_tolerance,
                                                 int max_intervals) {
  if (!(relative_tolerance > 0.0) || !std::isfinite(relative_tolerance))
    throw InvalidArgument("Fresnel table tolerance must be positive and finite");
  FresnelIntegralTable table;
  const std::function<Values(double)> G_of_u = [&](double u) {
    ++table.evaluations_;
    return exact(u * u);
  };
  table.intervals_ = 8;
  std::vector<Values> nodes = tabulate(G_of_u, table.intervals_);
  const Eigen::Index K = nodes.front().cols();
  if (K == 0) throw InvalidArgument("Fresnel table: no outputs to tabulate");
  table.outputs_ = K;
  const double half_tolerance = relative_tolerance / 2;  // one half for each table
  table.achieved_relative_error_ = refine_by_doubling(
      nodes, table.intervals_, G_of_u,
      [](const std::vector<Values>& v, int intervals, int i) { return cubic_interpolation(v, intervals, (i + 0.5) / intervals); },
      half_tolerance, max_intervals);
  const std::size_t count = nodes.size();
  table.nodes_.resize(static_cast<std::size_t>(K) * count * 3);
  for (Eigen::Index k = 0; k < K; ++k)
    for (std::size_t i = 0; i < count; ++i)
      Eigen::Map<Eigen::Vector3d>(table.nodes_.data() + (static_cast<std::size_t>(k) * count + i) * 3) = nodes[i].col(k);

  // The dense table, from the cubic one: no further calls of exact().
  const std::function<Values(double)> cubic_of_c = [&](double c) {
    return cubic_interpolation(nodes, table.intervals_, std::sqrt(c));
  };
  int dense_intervals = 64;
  std::vector<Values> dense = tabulate(cubic_of_c, dense_intervals);
  const double dense_error = refine_by_doubling(
      dense, dense_intervals, cubic_of_c,
      [](const std::vector<Values>& v, int, int i) -> Values {
        return 0.5 * (v[static_cast<std::size_t>(i)] + v[static_cast<std::size_t>(i) + 1]);
      },
      half_tolerance, kMaxDenseIntervals);
  if (dense_error > half_tolerance) return table;  // the lookups stay on the cubic table
  table.achieved_relative_error_ += dense_error;
  table.dense_intervals_ = dense_intervals;
  table.dense_.resize(static_cast<std::size_t>(K) * static_cast<std::size_t>(dense_intervals) * 6);
  for (Eigen::Index k = 0; k < K; ++k)
    for (int i = 0; i < dense_intervals; ++i) {
      double* g = table.dense_.data() +
                  (static_cast<std::size_t>(k) * static_cast<std::size_t>(dense_intervals) + static_cast<std::size_t>(i)) * 6;
      const Eigen::Vector3d g0 = dense[static_cast<std::size_t>(i)].col(k), g1 = dense[static_cast<std::size_t>(i) + 1].col(k);
      Eigen::Map<Eigen::Vector3d> node(g), difference(g + 3);
      node = g0;
      difference = g1 - g0;
    }
  return table;
}

}  // namespace specshade
