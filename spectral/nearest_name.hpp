#pragma once
// Names as users type them: comparison that ignores ASCII case, and the known name nearest to
// a mistyped one (Levenshtein distance, ignoring case), for "did you mean ...?" in errors.

#include <optional>
#include <span>
#include <string>
#include <string_view>

namespace specshade {

// a and b equal but for the case of ASCII letters.
bool equals_ignoring_case(std::string_view a, std::string_view b);

// The candidate nearest to name, if it is near enough to be what was meant: at most 1 edit
// for names up to 4 characters, 2 up to 8, 3 beyond. Ties go to the first candidate.
std::optional<std::string> nearest_name(std::string_view name, std::span<const std::string> candidates);

// " (did you mean 'D65'?)" for the nearest candidate, or "" when none is near.
std::string did_you_mean(std::string_view name, std::span<const std::string> candidates);

}  // namespace specshade
