#include "analysis/timing_spread.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "analysis/error_statistics.hpp"

namespace specshade {

TimingSpread timing_spread(std::vector<double> samples) {
  if (samples.empty()) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    return {nan, nan, nan};
  }
  std::sort(samples.begin(), samples.end());
  return {percentile_linear(samples, 50.0), samples.front(), samples.back()};
}

bool tied(const TimingSpread& a, const TimingSpread& b) {
  return std::abs(a.median - b.median) <= std::max(a.width(), b.width());
}

}  // namespace specshade
