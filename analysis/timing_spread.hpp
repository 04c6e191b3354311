#pragma once
// The run-to-run spread of repeated timings, reported beside the median so that a reader (and
// the bench's picks) can tell a real difference from the noise of a busy machine.

#include <vector>

namespace specshade {

struct TimingSpread {
  double median = 0.0;  // numpy's linear percentile 50 (error_statistics.hpp)
  double min = 0.0;     // the fastest run
  double max = 0.0;     // the slowest run
  double width() const { return max - min; }
};

// The spread of samples (> 0 of them; NaN everywhere for none).
TimingSpread timing_spread(std::vector<double> samples);

// Whether two medians are closer than the larger of the two spreads: the runs do not tell
// which is faster.
bool tied(const TimingSpread& a, const TimingSpread& b);

}  // namespace specshade
