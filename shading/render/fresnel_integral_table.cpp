#include "shading/render/fresnel_integral_table.hpp"

#include <algorithm>
#include <cmath>

#include "shading/models/geometry.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {

namespace {

// The stencil of 4-point Lagrange interpolation in u on the uniform nodes: first node and
// weights (shifted at the ends so that the stencil stays inside the table; linear when the
// table has fewer than 3 intervals).
struct Stencil {
  std::size_t first = 0;
  int count = 4;
  double w[4] = {0, 0, 0, 0};
};

Stencil stencil(int intervals, double u) {
  const double s = std::clamp(u, 0.0, 1.0) * intervals;
  const int i = std::clamp(static_cast<int>(s), 0, intervals - 1);
  Stencil st;
  if (intervals < 3) {
    st.first = static_cast<std::size_t>(i);
    st.count = 2;
    st.w[1] = s - i;
    st.w[0] = 1.0 - st.w[1];
    return st;
  }
  const int first = std::clamp(i - 1, 0, intervals - 3);
  const double t = s - first;  // position relative to nodes first .. first + 3
  st.first = static_cast<std::size_t>(first);
  // The Lagrange basis on the nodes 0, 1, 2, 3, with the 1/6 and 1/2 as multiplications.
  constexpr double kSixth = 1.0 / 6.0;
  const double t1 = t - 1, t2 = t - 2, t3 = t - 3;
  st.w[0] = -kSixth * (t1 * t2 * t3);
  st.w[1] = 0.5 * (t * t2 * t3);
  st.w[2] = -0.5 * (t * t1 * t3);
  st.w[3] = kSixth * (t * t1 * t2);
  return st;
}

FresnelIntegralTable::Values interpolate(const std::vector<FresnelIntegralTable::Values>& nodes, int intervals, double u) {
  const Stencil st = stencil(intervals, u);
  FresnelIntegralTable::Values v = st.w[0] * nodes[st.first];
  for (int j = 1; j < st.count; ++j) v += st.w[j] * nodes[st.first + static_cast<std::size_t>(j)];
  return v;
}

}  // namespace

FresnelIntegralTable FresnelIntegralTable::build(const std::function<Values(double)>& exact, double relative_tolerance,
                                                 int max_intervals) {
  if (!(relative_tolerance > 0.0) || !std::isfinite(relative_tolerance))
    throw InvalidArgument("Fresnel table tolerance must be positive and finite");
  FresnelIntegralTable table;
  auto G = [&](double u) {
    ++table.evaluations_;
    return exact(u * u);
  };
  table.intervals_ = 8;
  std::vector<Values> nodes;  // while building: G at the nodes, all outputs together
  for (int i = 0; i <= table.intervals_; ++i) nodes.push_back(G(static_cast<double>(i) / table.intervals_));
  const Eigen::Index K = nodes.front().cols();
  if (K == 0) throw InvalidArgument("Fresnel table: no outputs to tabulate");
  const Eigen::RowVector3d luminance = CIE1931_RGB_luminance();
  for (;;) {
    Eigen::RowVectorXd max_Y = Eigen::RowVectorXd::Zero(K);
    for (const Values& v : nodes) max_Y = max_Y.cwiseMax((luminance * v).cwiseAbs());
    const Eigen::RowVectorXd floor_Y = (1e-12 * max_Y).cwiseMax(1e-300);
    // Midpoints: checked now, and the new nodes if the table has to double.
    std::vector<Values> midpoints;
    midpoints.reserve(static_cast<std::size_t>(table.intervals_));
    double worst = 0;
    for (int i = 0; i < table.intervals_; ++i) {
      const double u = (i + 0.5) / table.intervals_;
      Values g = G(u);
      const Eigen::RowVectorXd error = (interpolate(nodes, table.intervals_, u) - g).cwiseAbs().colwise().maxCoeff();
      const Eigen::RowVectorXd Y = (luminance * g).cwiseAbs().cwiseMax(floor_Y);
      worst = std::max(worst, error.cwiseQuotient(Y).maxCoeff());
      midpoints.push_back(std::move(g));
    }
    table.achieved_relative_error_ = worst;
    if (worst <= relative_tolerance || 2 * table.intervals_ > max_intervals) break;
    std::vector<Values> doubled;
    doubled.reserve(2 * nodes.size());
    for (int i = 0; i < table.intervals_; ++i) {
      doubled.push_back(std::move(nodes[static_cast<std::size_t>(i)]));
      doubled.push_back(std::move(midpoints[static_cast<std::size_t>(i)]));
    }
    doubled.push_back(std::move(nodes.back()));
    nodes = std::move(doubled);
    table.intervals_ *= 2;
  }
  table.outputs_ = K;
  const std::size_t count = nodes.size();
  table.nodes_.resize(static_cast<std::size_t>(K) * count * 3);
  for (Eigen::Index k = 0; k < K; ++k)
    for (std::size_t i = 0; i < count; ++i)
      Eigen::Map<Eigen::Vector3d>(table.nodes_.data() + (static_cast<std::size_t>(k) * count + i) * 3) = nodes[i].col(k);
  return table;
}

RGB FresnelIntegralTable::operator()(double cos_theta, Eigen::Index k) const {
  const Stencil st = stencil(intervals_, std::sqrt(clamp_cosine(cos_theta)));
  const double* g = nodes_.data() + (static_cast<std::size_t>(k) * static_cast<std::size_t>(intervals_ + 1) + st.first) * 3;
  RGB v = st.w[0] * Eigen::Map<const Eigen::Array3d>(g);
  for (int j = 1; j < st.count; ++j) v += st.w[j] * Eigen::Map<const Eigen::Array3d>(g + 3 * j);
  return v;
}

}  // namespace specshade
