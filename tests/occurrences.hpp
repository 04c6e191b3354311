#pragma once
// Test support: how often a string occurs in a text (occurrences that do not overlap).

#include <cstddef>
#include <string>

namespace specshade::test_support {

inline std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + what.size())) ++n;
  return n;
}

}  // namespace specshade::test_support
