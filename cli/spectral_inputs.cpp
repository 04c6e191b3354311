#include "cli/spectral_inputs.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <iterator>

#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/io/spectral_file.hpp"
#include "spectral/reflectance_range.hpp"
#include "spectral/sample_sets.hpp"

namespace specshade::cli {

namespace {

constexpr const char* kStandardInputName = "<stdin>";

void add_diagnostics(const SpectralTable& table, InputDiagnostics* diagnostics) {
  if (diagnostics == nullptr) return;
  diagnostics->notes.insert(diagnostics->notes.end(), table.notes.begin(), table.notes.end());
  diagnostics->warnings.insert(diagnostics->warnings.end(), table.warnings.begin(), table.warnings.end());
}

std::string standard_input_text() {
  std::string text((std::istreambuf_iterator<char>(std::cin)), std::istreambuf_iterator<char>());
  if (std::cin.bad()) throw ParseError(kStandardInputName, 0, "read error");
  return text;
}

MultiSpectralDistributions load_one(const std::string& source, const SampleReading& reading,
                                    InputDiagnostics& diagnostics) {
  if (source == "-") {
    SpectralTable table = read_spectral_text(standard_input_text(), kStandardInputName, reading.layout);
    add_diagnostics(table, &diagnostics);
    return std::move(table.distributions);
  }
  if (std::filesystem::exists(source)) {
    SpectralTable table = read_spectral_file(source, reading.layout);
    add_diagnostics(table, &diagnostics);
    return std::move(table.distributions);
  }
  if (const auto path = builtin_sample_set_path(source)) return dataset(*path).distributions;
  std::string names;
  for (const auto& name : builtin_sample_set_names()) names += (names.empty() ? "" : ", ") + name;
  throw ParseError(source, 0, "no such file (and not a built-in sample set: " + names + ")");
}

// The values times factor.
MultiSpectralDistributions scaled(const MultiSpectralDistributions& d, double factor) {
  return MultiSpectralDistributions(d.wavelengths_nm(), d.values() * factor, d.labels(), d.name(), d.interpolation(),
                                    d.extrapolation());
}

}  // namespace

std::vector<std::string> builtin_sample_set_names() { return specshade::builtin_sample_set_names(); }

MultiSpectralDistributions load_samples(const std::vector<std::string>& sources, const SampleReading& reading,
                                        InputDiagnostics& diagnostics) {
  if (sources.empty()) throw InvalidArgument("no samples given");
  if (std::count(sources.begin(), sources.end(), "-") > 1) throw InvalidArgument("standard input ('-') given twice");
  if (reading.scale && !(*reading.scale > 0))
    throw InvalidArgument(fmt::format("--scale: expected a positive factor, got {:g}", *reading.scale));
  std::vector<MultiSpectralDistributions> parts;
  for (const auto& source : sources) {
    MultiSpectralDistributions part = load_one(source, reading, diagnostics);
    const std::string name = source == "-" ? kStandardInputName : source;
    if (reading.scale) {
      part = scaled(part, *reading.scale);
    } else if (reading.reflectances && looks_like_percent(part)) {
      diagnostics.notes.push_back(fmt::format(
          "{}: reflectances up to {:g} read as percent and divided by 100 (--scale 1 to use them as they are)", name,
          part.values().maxCoeff()));
      part = scaled(part, 0.01);
    }
    if (reading.reflectances)
      if (const std::string range = reflectance_range_warning(part); !range.empty())
        diagnostics.warnings.push_back(name + ": " + range +
                                       "; read as reflectances (use --emissive for light sources), used as given");
    parts.push_back(std::move(part));
  }
  if (sources.size() == 1) return std::move(parts.front());
  // Several sources: bring all onto the first one's grid only if they share it; otherwise
  // the union is not a common grid, so keep them apart by resampling each to 1 nm.
  const auto& grid = parts.front().wavelengths_nm();
  bool common = true;
  for (const auto& part : parts) common = common && part.wavelengths_nm() == grid;
  std::vector<double> wavelengths = grid;
  if (!common) {
    wavelengths.clear();
    for (double w = 360.0; w <= 830.0; w += 1.0) wavelengths.push_back(w);
  }
  std::vector<std::string> labels;
  std::vector<Eigen::MatrixXd> blocks;
  Eigen::Index columns = 0;
  for (std::size_t p = 0; p < parts.size(); ++p) {
    const auto part = common ? parts[p] : parts[p].resampled(wavelengths);
    for (const auto& label : part.labels()) labels.push_back(sources[p] + ":" + label);
    blocks.push_back(part.values());
    columns += part.values().cols();
  }
  Eigen::MatrixXd values(static_cast<Eigen::Index>(wavelengths.size()), columns);
  Eigen::Index at = 0;
  for (const auto& block : blocks) {
    values.middleCols(at, block.cols()) = block;
    at += block.cols();
  }
  return MultiSpectralDistributions(std::move(wavelengths), std::move(values), std::move(labels), "samples",
                                    common ? parts.front().interpolation() : Interpolation::Linear);
}

SpectralDistribution load_illuminant(const std::string& name_or_file, const std::string& column,
                                     InputDiagnostics* diagnostics) {
  if (!std::filesystem::exists(name_or_file)) return illuminant(name_or_file);
  const auto table = read_spectral_file(name_or_file);
  add_diagnostics(table, diagnostics);
  const auto& d = table.distributions;
  if (!column.empty()) return d.channel(column);
  if (d.channel_count() != 1)
    throw ParseError(name_or_file, 0,
                     "the file has " + std::to_string(d.channel_count()) + " columns; choose one with --illuminant-column");
  return d.channel(0);
}

void print_diagnostics(std::ostream& err, const InputDiagnostics& diagnostics) {
  for (const auto& note : diagnostics.notes) err << "specshade: note: " << note << "\n";
  for (const auto& warning : diagnostics.warnings) err << "specshade: warning: " << warning << "\n";
}

}  // namespace specshade::cli
