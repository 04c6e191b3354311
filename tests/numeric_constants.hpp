#pragma once
// Test support: π and the non-finite doubles the edge-case tests feed in.

#include <limits>
#include <numbers>

namespace specshade::test_support {

inline constexpr double kPi = std::numbers::pi;
inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace specshade::test_support
