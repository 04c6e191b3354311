#include "spectral/upsampling/upsampling.hpp"

#include <array>
#include <fmt/format.h>

#include "spectral/enum_names.hpp"
#include "spectral/errors.hpp"
#include "spectral/upsampling/jakob2019.hpp"
#include "spectral/upsampling/mallett2019.hpp"
#include "spectral/upsampling/smits1999.hpp"
#include "spectral/upsampling/upsampling_space.hpp"

namespace specshade {

namespace {

constexpr std::array kUpsamplingMethodNames{EnumName<UpsamplingMethod>{UpsamplingMethod::Jakob2019, "jakob2019"},
                                            EnumName<UpsamplingMethod>{UpsamplingMethod::Mallett2019, "mallett2019"},
                                            EnumName<UpsamplingMethod>{UpsamplingMethod::Smits1999, "smits1999"}};

void require_srgb(const std::string& space, UpsamplingMethod method) {
  upsampling_space(space);  // unknown names fail with the list of spaces
  if (space != "srgb")
    throw InvalidArgument(fmt::format("upsampling method {} is defined for the srgb space only, not '{}'",
                                      to_string(method), space));
}

}  // namespace

UpsamplingMethod parse_upsampling_method(std::string_view name) {
  return parse_enum(name, kUpsamplingMethodNames, "upsampling method");
}

std::string to_string(UpsamplingMethod method) { return enum_name(method, kUpsamplingMethodNames); }

std::string upsampling_method_names() { return enum_name_list(kUpsamplingMethodNames); }

SpectralDistribution rgb_to_spectrum(const Eigen::Vector3d& rgb, const std::string& space, UpsamplingMethod method) {
  check_upsampling_rgb(rgb, "rgb_to_spectrum");
  switch (method) {
    case UpsamplingMethod::Jakob2019: {
      const Eigen::Vector3d c = jakob2019_coefficients(rgb, space);
      const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
      std::vector<double> values(nodes.size());
      jakob2019_evaluate(c, nodes, values);
      return SpectralDistribution(nodes, std::move(values), "jakob2019", Interpolation::Linear);
    }
    case UpsamplingMethod::Mallett2019:
      require_srgb(space, method);
      return mallett2019_spectrum(rgb);
    case UpsamplingMethod::Smits1999:
      require_srgb(space, method);
      return smits1999_spectrum(rgb);
  }
  throw InvalidArgument("rgb_to_spectrum: unknown upsampling method");
}

MultiSpectralDistributions rgb_to_spectra(const std::vector<Eigen::Vector3d>& rgb, const std::string& space,
                                          UpsamplingMethod method, std::vector<std::string> labels) {
  if (!labels.empty() && labels.size() != rgb.size())
    throw InvalidArgument(fmt::format("rgb_to_spectra: {} labels for {} triples", labels.size(), rgb.size()));
  if (rgb.empty()) throw InvalidArgument("rgb_to_spectra: no RGB triples");
  const std::vector<double> nodes = kUpsamplingShape.wavelengths_nm();
  Eigen::MatrixXd values(static_cast<Eigen::Index>(nodes.size()), static_cast<Eigen::Index>(rgb.size()));
  for (std::size_t n = 0; n < rgb.size(); ++n) {
    SpectralDistribution sd;
    try {
      sd = rgb_to_spectrum(rgb[n], space, method);
    } catch (const InvalidArgument& e) {
      throw InvalidArgument(fmt::format("triple {}: {}", n + 1, e.what()));
    }
    for (std::size_t i = 0; i < nodes.size(); ++i)
      values(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(n)) = sd.values()[i];
    if (labels.size() < rgb.size())
      labels.push_back(fmt::format("{:.10g},{:.10g},{:.10g}", rgb[n][0], rgb[n][1], rgb[n][2]));
  }
  return MultiSpectralDistributions(nodes, std::move(values), std::move(labels), "upsampled " + to_string(method),
                                    Interpolation::Linear);
}

}  // namespace specshade
