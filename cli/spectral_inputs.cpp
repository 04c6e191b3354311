#include "cli/spectral_inputs.hpp"

#include <filesystem>

#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/reflectance_range.hpp"
#include "spectral/sample_sets.hpp"
#include "spectral/io/spectral_file.hpp"

namespace specshade::cli {

namespace {

void add_warnings(const SpectralTable& table, std::vector<std::string>* file_warnings) {
  if (file_warnings != nullptr) file_warnings->insert(file_warnings->end(), table.warnings.begin(), table.warnings.end());
}

MultiSpectralDistributions load_one(const std::string& source, std::vector<std::string>* file_warnings) {
  if (std::filesystem::exists(source)) {
    SpectralTable table = read_spectral_file(source);
    add_warnings(table, file_warnings);
    return std::move(table.distributions);
  }
  if (const auto path = builtin_sample_set_path(source)) return dataset(*path).distributions;
  std::string names;
  for (const auto& name : builtin_sample_set_names()) names += (names.empty() ? "" : ", ") + name;
  throw ParseError(source, 0, "no such file (and not a built-in sample set: " + names + ")");
}

}  // namespace

std::vector<std::string> builtin_sample_set_names() { return specshade::builtin_sample_set_names(); }

MultiSpectralDistributions load_samples(const std::vector<std::string>& sources,
                                        std::vector<std::string>* reflectance_warnings,
                                        std::vector<std::string>* file_warnings) {
  if (sources.empty()) throw InvalidArgument("no samples given");
  std::vector<MultiSpectralDistributions> parts;
  for (const auto& source : sources) {
    parts.push_back(load_one(source, file_warnings));
    if (reflectance_warnings != nullptr)
      if (const std::string range = reflectance_range_warning(parts.back()); !range.empty())
        reflectance_warnings->push_back(std::string(source).append(": ").append(range));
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
                                     std::vector<std::string>* file_warnings) {
  if (!std::filesystem::exists(name_or_file)) return illuminant(name_or_file);
  const auto table = read_spectral_file(name_or_file);
  add_warnings(table, file_warnings);
  const auto& d = table.distributions;
  if (!column.empty()) return d.channel(column);
  if (d.channel_count() != 1)
    throw ParseError(name_or_file, 0,
                     "the file has " + std::to_string(d.channel_count()) + " columns; choose one with --illuminant-column");
  return d.channel(0);
}

}  // namespace specshade::cli
