#pragma once
// Test support: a whole file as bytes in a string ("" when it cannot be read).

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace specshade::test_support {

inline std::string file_contents(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace specshade::test_support
