#pragma once
// The input counts of the heavy randomised tests, scaled by the environment variable
// SPECSHADE_STRESS_SCALE (a number > 0; unset or empty: 1, the full counts). CI's sanitizer
// run (.ci/sanitizers) sets 0.1: under ASan + UBSan every evaluation is checked at ~10x the
// cost, and the full counts run in the plain test suite. A value that is not a positive
// number fails the test that reads it, so a typo cannot silently skip the inputs.

#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace specshade::test_support {

inline double stress_scale() {
  const char* text = std::getenv("SPECSHADE_STRESS_SCALE");
  if (text == nullptr || *text == '\0') return 1.0;
  char* end = nullptr;
  const double scale = std::strtod(text, &end);
  if (*end != '\0' || !std::isfinite(scale) || !(scale > 0.0))
    throw std::invalid_argument(std::string("SPECSHADE_STRESS_SCALE must be a number > 0, not '") + text + "'");
  return scale;
}

// count × SPECSHADE_STRESS_SCALE, rounded, at least `minimum`.
inline int scaled_count(int count, int minimum = 1) {
  const double scaled = std::round(static_cast<double>(count) * stress_scale());
  if (scaled >= 2147483647.0) return 2147483647;
  return scaled < minimum ? minimum : static_cast<int>(scaled);
}

}  // namespace specshade::test_support
