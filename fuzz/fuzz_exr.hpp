#pragma once
// The EXR readers take a path: each input is written to one file in a private temp folder.
//
// Inputs whose header declares more than the file holds are rejected by the readers
// themselves (image/exr_header_check.hpp) before OpenEXR sees them, so every input goes
// to the parser.
#include <fstream>

#include "fuzz_common.hpp"

namespace specshade_fuzz {

inline const std::string& write_input_file(const std::uint8_t* data, std::size_t size) {
  static const std::string path = (scratch_directory() / "input.exr").string();
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) {
    std::perror("fuzz harness: cannot write the input file");
    std::abort();
  }
  return path;
}

}  // namespace specshade_fuzz
