#pragma once
// Summary statistics of a per-pixel error (e.g. ΔE00 from analysis/colour_error.hpp) over
// the pixels a mask selects.
//
// Percentiles use linear interpolation between order statistics, numpy's default
// (numpy.percentile, method="linear"; Hyndman & Fan 1996, definition 7): for n sorted
// values v[0..n-1], the p-th percentile is at rank h = (n - 1) p / 100, i.e.
// v[floor h] + (h - floor h) (v[floor h + 1] - v[floor h]).

#include <cstddef>
#include <cstdint>
#include <span>

namespace specshade {

struct ErrorStatistics {
  std::size_t count = 0;             // values used (selected by the mask and finite)
  std::size_t non_finite_count = 0;  // selected values that were NaN or infinite, left out
  double mean = 0.0;
  double median = 0.0;  // 50th percentile
  double p95 = 0.0;     // 95th percentile
  double p99 = 0.0;     // 99th percentile
  double max = 0.0;
  double share_above_1 = 0.0;          // fraction of the values > 1 (ΔE00 ≈ 1: just noticeable)
  double threshold = 2.0;              // the threshold given to error_statistics
  double share_above_threshold = 0.0;  // fraction of the values > threshold
};

// The p-th percentile (0 <= p <= 100) of sorted values by linear interpolation (see above);
// 0 for no values. Throws InvalidArgument for p outside [0, 100].
double percentile_linear(std::span<const double> sorted_values, double p);

// Statistics of values[i] for every i with mask[i] != 0 (an empty mask selects all; otherwise
// it must have values.size() entries). Non-finite values are left out and counted. With no
// value left every statistic is 0 and count is 0. Throws InvalidArgument for a mask of the
// wrong size or a non-finite threshold.
ErrorStatistics error_statistics(std::span<const double> values, std::span<const std::uint8_t> mask = {},
                                 double threshold = 2.0);

}  // namespace specshade
