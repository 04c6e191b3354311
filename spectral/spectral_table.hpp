#pragma once
// What a spectral file holds: the distributions and the `# key: value` metadata of its
// header (title, kind, citation, licence, interpolation, extrapolation, ...).

#include <map>
#include <optional>
#include <string>
#include <vector>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

struct SpectralTable {
  MultiSpectralDistributions distributions;
  std::map<std::string, std::string> metadata;
  std::string source;  // file name (or dataset path) the table came from
  // What the reader accepted but the user should know, each "FILE:LINE: message" (e.g. a
  // header keyword that contradicts the field names, which were used instead).
  std::vector<std::string> warnings;
  // How the reader understood the file where it had to choose, each "FILE:LINE: message"
  // (e.g. metadata lines above the header skipped, trailing columns ignored).
  std::vector<std::string> notes;

  std::optional<std::string> metadata_value(const std::string& key) const {
    const auto it = metadata.find(key);
    if (it == metadata.end()) return std::nullopt;
    return it->second;
  }
};

}  // namespace specshade
