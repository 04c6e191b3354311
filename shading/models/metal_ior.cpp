#include "shading/models/metal_ior.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "shading/models/fresnel.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

constexpr std::string_view kPrefix = "metals/";
constexpr std::string_view kSuffix = ".csv";

std::string joined_metal_names() {
  std::string all;
  for (const auto& name : metal_names()) all += (all.empty() ? "" : ", ") + name;
  return all;
}

std::size_t column(const MultiSpectralDistributions& nk, std::string_view label) {
  if (const auto index = nk.find(label)) return *index;
  throw InvalidArgument("complex index '" + nk.name() + "': no column '" + std::string(label) +
                        "' (expected columns n and k)");
}

}  // namespace

std::vector<std::string> metal_names() {
  std::vector<std::string> names;
  for (const std::string& path : dataset_paths()) {
    const std::string_view p = path;
    if (p.size() > kPrefix.size() + kSuffix.size() && p.starts_with(kPrefix) && p.ends_with(kSuffix))
      names.emplace_back(p.substr(kPrefix.size(), p.size() - kPrefix.size() - kSuffix.size()));
  }
  std::sort(names.begin(), names.end());
  return names;
}

MultiSpectralDistributions metal_ior(std::string_view name) {
  const std::vector<std::string> names = metal_names();
  if (std::find(names.begin(), names.end(), name) == names.end())
    throw InvalidArgument("unknown metal '" + std::string(name) + "' (expected one of: " + joined_metal_names() + ")");
  const SpectralTable& table = dataset(std::string(kPrefix) + std::string(name) + std::string(kSuffix));
  const MultiSpectralDistributions& nk = table.distributions;
  const std::size_t n = column(nk, "n"), k = column(nk, "k");
  // Columns in the order n, k whatever the file's order.
  Eigen::MatrixXd values(nk.values().rows(), 2);
  values.col(0) = nk.values().col(static_cast<Eigen::Index>(n));
  values.col(1) = nk.values().col(static_cast<Eigen::Index>(k));
  return MultiSpectralDistributions(nk.wavelengths_nm(), std::move(values), {"n", "k"}, std::string(name),
                                    nk.interpolation(), nk.extrapolation());
}

MultiSpectralDistributions metal_ior(std::string_view name, Interpolation interpolation) {
  const MultiSpectralDistributions nk = metal_ior(name);
  return MultiSpectralDistributions(nk.wavelengths_nm(), nk.values(), nk.labels(), nk.name(), interpolation,
                                    nk.extrapolation());
}

SpectralDistribution normal_incidence_reflectance(const MultiSpectralDistributions& nk,
                                                  std::span<const double> wavelengths_nm) {
  const std::size_t n_column = column(nk, "n"), k_column = column(nk, "k");
  if (wavelengths_nm.empty())
    throw InvalidArgument("normal_incidence_reflectance of '" + nk.name() + "': no wavelengths");
  const MultiSpectralDistributions at = nk.resampled(wavelengths_nm);
  const Eigen::MatrixXd& v = at.values();
  std::vector<double> R(wavelengths_nm.size());
  for (std::size_t i = 0; i < R.size(); ++i) {
    const auto row = static_cast<Eigen::Index>(i);
    R[i] = normal_incidence_reflectance(v(row, static_cast<Eigen::Index>(n_column)),
                                        v(row, static_cast<Eigen::Index>(k_column)));
  }
  return SpectralDistribution({wavelengths_nm.begin(), wavelengths_nm.end()}, std::move(R), nk.name() + " R0",
                              nk.interpolation(), nk.extrapolation());
}

SpectralDistribution normal_incidence_reflectance(const MultiSpectralDistributions& nk) {
  const std::vector<double>& data_nm = nk.wavelengths_nm();
  if (data_nm.empty()) throw InvalidArgument("normal_incidence_reflectance of '" + nk.name() + "': no wavelengths");
  const double first_nm = std::min(300.0, std::floor(data_nm.front()));
  const double last_nm = std::max(830.0, std::ceil(data_nm.back()));
  std::vector<double> every_nm;
  every_nm.reserve(static_cast<std::size_t>(last_nm - first_nm) + 1);
  for (double w = first_nm; w <= last_nm; w += 1.0) every_nm.push_back(w);
  return normal_incidence_reflectance(nk, every_nm);
}

}  // namespace specshade
