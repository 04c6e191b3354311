#include "spectral/datasets.hpp"

#include <map>
#include <memory>
#include <mutex>

#include "spectral/io/csv_reader.hpp"
#include "spectral/embedded_datasets.hpp"
#include "spectral/errors.hpp"

namespace specshade {

namespace {

// Whether an embedded file is a spectral dataset: not a table of the kinds the CSV reader
// does not read as spectra (its '# kind:' line among the '#' lines at its top).
bool is_spectral_dataset(std::string_view text) {
  constexpr std::string_view kKindLine = "# kind: ";
  for (std::size_t position = 0; position < text.size() && text[position] == '#';) {
    std::size_t newline = text.find('\n', position);
    if (newline == std::string_view::npos) newline = text.size();
    std::string_view line = text.substr(position, newline - position);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.starts_with(kKindLine)) return line.substr(kKindLine.size()) != "jakob2019-coefficients";
    position = newline + 1;
  }
  return true;
}

}  // namespace

std::vector<std::string> dataset_paths() {
  std::vector<std::string> paths;
  for (const auto& file : detail::embedded_files())
    if (is_spectral_dataset(file.contents)) paths.emplace_back(file.path);
  return paths;
}

std::vector<std::string> data_file_paths() {
  std::vector<std::string> paths;
  for (const auto& file : detail::embedded_files()) paths.emplace_back(file.path);
  return paths;
}

std::string_view dataset_text(std::string_view path) {
  for (const auto& file : detail::embedded_files())
    if (file.path == path) return file.contents;
  throw InvalidArgument("no dataset 'data/" + std::string(path) + "' in this build of specshade");
}

const SpectralTable& dataset(std::string_view path) {
  static std::mutex mutex;
  static std::map<std::string, std::unique_ptr<SpectralTable>, std::less<>> cache;
  const std::lock_guard lock(mutex);
  if (const auto it = cache.find(path); it != cache.end()) return *it->second;
  auto table = std::make_unique<SpectralTable>(read_spectral_csv_text(dataset_text(path), "data/" + std::string(path)));
  return *cache.emplace(std::string(path), std::move(table)).first->second;
}

}  // namespace specshade
