#pragma once
// Round numbers for axes and colour bars: Heckbert's "nice numbers" (Graphics Gems, 1990,
// "Nice numbers for graph labels"), 1, 2, 5 or 10 times a power of ten.

#include <vector>

namespace specshade {

// The nice number near x > 0: with round, the nearest (1 below 1.5, 2 below 3, 5 below 7,
// else 10, times the power of ten); without, the smallest nice number >= x.
double nice_number(double x, bool round);

// Ticks k · step for k = 0, 1, ... up to max_value (> 0, finite), step the nice number near
// max_value / (target − 1): for max_value 10 and target 5, 0 2 4 6 8 10 — round values, the
// last tick at or below max_value.
std::vector<double> nice_ticks_from_zero(double max_value, int target = 5);

}  // namespace specshade
