#pragma once
// ASCII case for names, keywords and file extensions typed by users or written in files
// (illuminant names, CGATS and ENVI keywords, ".CSV"): only 'A'-'Z' are lowered, whatever the
// C or C++ locale, so that a name matches the same way on every machine.

#include <filesystem>
#include <string>
#include <string_view>

namespace specshade {

constexpr char ascii_lower(char c) { return c >= 'A' && c <= 'Z' ? static_cast<char>(c - 'A' + 'a') : c; }

inline std::string ascii_lower(std::string_view text) {
  std::string lowered(text);
  for (char& c : lowered) c = ascii_lower(c);
  return lowered;
}

// a and b equal but for the case of ASCII letters.
constexpr bool equals_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (ascii_lower(a[i]) != ascii_lower(b[i])) return false;
  return true;
}

// The extension of path with its dot, lower case: ".exr" for "scan.EXR", "" for none.
inline std::string lower_case_extension(std::string_view path) {
  return ascii_lower(std::filesystem::path(path).extension().string());
}

}  // namespace specshade
