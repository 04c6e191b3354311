#include "spectral/datasets.hpp"

#include <map>
#include <memory>
#include <mutex>

#include "spectral/io/csv_reader.hpp"
#include "spectral/embedded_datasets.hpp"
#include "spectral/errors.hpp"

namespace specshade {

std::vector<std::string> dataset_paths() {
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
