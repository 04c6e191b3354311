#include "analysis/error_statistics.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {

double percentile_linear(std::span<const double> sorted_values, double p) {
  if (!(p >= 0.0 && p <= 100.0)) throw InvalidArgument("percentile: p must be within [0, 100]");
  if (sorted_values.empty()) return 0.0;
  const double h = static_cast<double>(sorted_values.size() - 1) * p / 100.0;
  const auto lower = static_cast<std::size_t>(std::floor(h));
  if (lower + 1 >= sorted_values.size()) return sorted_values.back();
  const double fraction = h - static_cast<double>(lower);
  const double a = sorted_values[lower];
  const double b = sorted_values[lower + 1];
  const double value = a + fraction * (b - a);
  return std::isfinite(value) ? value : (1.0 - fraction) * a + fraction * b;  // b - a overflowed
}

ErrorStatistics error_statistics(std::span<const double> values, std::span<const std::uint8_t> mask,
                                 double threshold) {
  if (!mask.empty() && mask.size() != values.size())
    throw InvalidArgument("error_statistics: the mask has " + std::to_string(mask.size()) + " entries for " +
                          std::to_string(values.size()) + " values");
  if (!std::isfinite(threshold)) throw InvalidArgument("error_statistics: the threshold must be finite");
  ErrorStatistics stats;
  stats.threshold = threshold;
  std::vector<double> used;
  used.reserve(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (!mask.empty() && mask[i] == 0) continue;
    if (!std::isfinite(values[i])) {
      ++stats.non_finite_count;
      continue;
    }
    used.push_back(values[i]);
  }
  if (used.empty()) return stats;
  std::sort(used.begin(), used.end());
  stats.count = used.size();
  const auto n = static_cast<double>(used.size());
  // Mean by Kahan-compensated summation, so a large image does not lose digits.
  double sum = 0.0;
  double compensation = 0.0;
  std::size_t above_1 = 0;
  std::size_t above_threshold = 0;
  for (double v : used) {
    const double y = v - compensation;
    const double t = sum + y;
    compensation = (t - sum) - y;
    sum = t;
    if (v > 1.0) ++above_1;
    if (v > threshold) ++above_threshold;
  }
  double mean = sum / n;
  if (!std::isfinite(mean)) {  // finite values can still overflow a sum (1e308 + 1e308)
    mean = 0.0;
    for (std::size_t i = 0; i < used.size(); ++i) mean += (used[i] - mean) / static_cast<double>(i + 1);
  }
  stats.mean = std::clamp(mean, used.front(), used.back());
  stats.median = percentile_linear(used, 50.0);
  stats.p95 = percentile_linear(used, 95.0);
  stats.p99 = percentile_linear(used, 99.0);
  stats.max = used.back();
  stats.share_above_1 = static_cast<double>(above_1) / n;
  stats.share_above_threshold = static_cast<double>(above_threshold) / n;
  return stats;
}

}  // namespace specshade
