#include "shading/render/fresnel_integral_table.hpp"

#include <algorithm>
#include <cmath>

#include "shading/models/geometry.hpp"
#include "spectral/errors.hpp"
#include "spectral/sample_colours.hpp"

namespace specshade {

namespace {

FresnelIntegralTable::Values interpolate(const std::vector<FresnelIntegralTable::Values>& nodes, int intervals, double u) {
  const FresnelIntegralTable::Stencil st = FresnelIntegralTable::stencil(intervals, u);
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


}  // namespace specshade
