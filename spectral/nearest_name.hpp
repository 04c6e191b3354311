#pragma once
// Names as users type them: the known name nearest to a mistyped one (Levenshtein distance,
// ignoring ASCII case), for "did you mean ...?" in errors; the comparison that ignores ASCII
// case is spectral/ascii_case.hpp's.

#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "spectral/ascii_case.hpp"

namespace specshade {

// The candidate nearest to name, if it is near enough to be what was meant: at most 1 edit
// for names up to 4 characters, 2 up to 8, 3 beyond. Ties go to the first candidate.
std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string> candidates);

// " (did you mean 'D65'?)" for the nearest candidate, or "" when none is near.
std::string did_you_mean(std::string_view name, std::span<const std::string> candidates);

}  // namespace specshade
