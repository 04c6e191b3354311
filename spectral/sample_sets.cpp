#include "spectral/sample_sets.hpp"

#include <map>

namespace specshade {

namespace {

const std::map<std::string, std::string, std::less<>>& builtin_sets() {
  static const std::map<std::string, std::string, std::less<>> sets{
      {"colorchecker", "reflectances/colorchecker_babelcolor_avg.csv"},
      {"colorchecker-ohta", "reflectances/colorchecker_ohta.csv"},
      {"cri-tcs", "reflectances/cie_cri_tcs.csv"},
      {"cie224-ces", "reflectances/cie224_2017_ces_1nm.csv"},
  };
  return sets;
}

}  // namespace

std::vector<std::string> builtin_sample_set_names() {
  std::vector<std::string> names;
  for (const auto& [name, path] : builtin_sets()) names.push_back(name);
  return names;
}

std::optional<std::string> builtin_sample_set_path(std::string_view name) {
  if (const auto it = builtin_sets().find(name); it != builtin_sets().end()) return it->second;
  return std::nullopt;
}

}  // namespace specshade
