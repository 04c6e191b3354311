#include "spectral/illuminants.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <optional>

#include "spectral/blackbody.hpp"
#include "spectral/datasets.hpp"
#include "spectral/daylight.hpp"
#include "spectral/errors.hpp"
#include "spectral/nearest_name.hpp"

namespace specshade {

namespace {

struct TableColumn {
  const char* dataset_path;
  const char* suffix;  // appended to the column name to form the illuminant name
};

constexpr TableColumn kTables[] = {
    {"illuminants/cie_a.csv", ""},         {"illuminants/cie_c.csv", ""},       {"illuminants/cie_d50.csv", "-1nm"},
    {"illuminants/cie_d55.csv", ""},       {"illuminants/cie_d65.csv", "-1nm"}, {"illuminants/cie_d75.csv", ""},
    {"illuminants/cie_f_5nm.csv", ""},     {"illuminants/cie_fl3_5nm.csv", ""}, {"illuminants/cie_fl_1nm.csv", "-1nm"},
    {"illuminants/cie_led_1nm.csv", ""},
};

std::optional<double> kelvin_suffix(std::string_view name, std::string_view prefix, std::size_t min_digits,
                                    std::size_t max_digits) {
  if (name.substr(0, prefix.size()) != prefix) return std::nullopt;
  const std::string_view digits = name.substr(prefix.size());
  if (digits.size() < min_digits || digits.size() > max_digits) return std::nullopt;
  if (!std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); }))
    return std::nullopt;
  int kelvin = 0;
  std::from_chars(digits.data(), digits.data() + digits.size(), kelvin);
  return static_cast<double>(kelvin);
}

// D65 and D50 are defined by their 5 nm tables (ISO/CIE 11664-2:2022 Table B.1); the CIE's
// 1 nm files are those tables interpolated linearly and rounded to 6 significant digits. The
// names D65 and D50 therefore take the 5 nm rows of the 1 nm files (the defining values,
// digit for digit) with linear interpolation, which is exact to the definition and is what
// colour-science uses; D65-1nm and D50-1nm are the rounded 1 nm tables as published.
std::optional<SpectralDistribution> daylight_5nm_table(const std::string& name) {
  const char* path = name == "D65" ? "illuminants/cie_d65.csv" : name == "D50" ? "illuminants/cie_d50.csv" : nullptr;
  if (path == nullptr) return std::nullopt;
  const auto table = dataset(path).distributions.channel(0);
  std::vector<double> wavelengths, values;
  for (std::size_t i = 0; i < table.size(); ++i) {
    const double w = table.wavelengths_nm()[i];
    if (std::fmod(w, 5.0) != 0.0) continue;
    wavelengths.push_back(w);
    values.push_back(table.values()[i]);
  }
  return SpectralDistribution(std::move(wavelengths), std::move(values), name, Interpolation::Linear,
                              Extrapolation::Constant);
}

// The canonical spelling of a name typed in any case: upper case but the "-1nm" suffix; and
// colour-science's FL1..FL12 for the CIE's F1..F12 (FL3.1..FL3.15 are their own series).
std::string normalise(std::string_view name) {
  std::string n(name);
  std::transform(n.begin(), n.end(), n.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
  if (n.ends_with("-1NM")) n.replace(n.size() - 2, 2, "nm");
  if (n.rfind("FL", 0) == 0) {
    std::size_t digits_end = 2;
    while (digits_end < n.size() && std::isdigit(static_cast<unsigned char>(n[digits_end]))) ++digits_end;
    const bool alias = digits_end > 2 && digits_end <= 4 && (digits_end == n.size() || n[digits_end] == '-') &&
                       std::stoi(n.substr(2, digits_end - 2)) >= 1 && std::stoi(n.substr(2, digits_end - 2)) <= 12;
    if (alias) n.erase(1, 1);
  }
  return n;
}

}  // namespace

std::vector<std::string> illuminant_names() {
  std::vector<std::string> names{"E", "D50", "D65"};
  for (const auto& table : kTables)
    for (const auto& label : dataset(table.dataset_path).distributions.labels()) names.push_back(label + table.suffix);
  return names;
}

SpectralDistribution illuminant(std::string_view requested) {
  const std::string name = normalise(requested);
  if (name == "E") return SpectralDistribution::constant(100.0, {300, 830, 1}, "E");
  if (auto daylight = daylight_5nm_table(name)) return *daylight;
  for (const auto& table : kTables) {
    const std::string_view suffix = table.suffix;
    if (name.size() <= suffix.size() || std::string_view(name).substr(name.size() - suffix.size()) != suffix) continue;
    const auto& distributions = dataset(table.dataset_path).distributions;
    if (const auto index = distributions.find(std::string_view(name).substr(0, name.size() - suffix.size()))) {
      auto sd = distributions.channel(*index);
      sd.set_name(name);
      return sd;
    }
  }
  if (const auto kelvin = kelvin_suffix(name, "D", 4, 5)) {
    auto sd = sd_CIE_illuminant_D_series(CCT_to_xy_CIE_D(*kelvin));
    sd.set_name(name);
    return sd;
  }
  // BB<kelvin> on CIE 015's c2; BB<kelvin>-CODATA on CODATA 2018's hc/k (blackbody.hpp).
  constexpr std::string_view codata_suffix = "-CODATA";
  const bool codata = name.size() > codata_suffix.size() && std::string_view(name).ends_with(codata_suffix);
  const std::string_view blackbody_name =
      codata ? std::string_view(name).substr(0, name.size() - codata_suffix.size()) : std::string_view(name);
  if (const auto kelvin = kelvin_suffix(blackbody_name, "BB", 3, 6)) {
    auto sd = sd_blackbody(*kelvin, {300, 830, 1}, codata ? kPlanckC2_CODATA2018_mK : kPlanckC2_CIE015_mK);
    sd.set_name(name);
    return sd;
  }
  throw InvalidArgument("unknown illuminant '" + std::string(requested) + "'" + did_you_mean(requested, illuminant_names()) +
                        " (expected A, C, D50, D55, D65, D75, E, F1..F12, FL3.1..FL3.15, F1-1nm.., LED-B1..LED-V2, "
                        "D<kelvin> for CIE daylight at 4000-25000 K, BB<kelvin> for a blackbody (CIE 015 c2; BB<kelvin>-CODATA for "
                        "CODATA 2018 hc/k), or a file)");
}

}  // namespace specshade
