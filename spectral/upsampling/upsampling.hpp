#pragma once
// RGB -> reflectance spectrum ("spectral upsampling"): one entry point for the methods of
// jakob2019.hpp (Jakob & Hanika 2019, sigmoid-polynomial table with Newton refinement; srgb,
// display-p3, rec2020, acescg), mallett2019.hpp (Mallett & Yuksel 2019, three sRGB bases)
// and smits1999.hpp (Smits 1999, seven bases), the latter two for srgb only. Inputs are
// linear RGB in [0, 1]; spectra are sampled every 1 nm over 360-830 nm (kUpsamplingShape),
// the convention of upsampling_space.hpp.

#include <Eigen/Core>
#include <string>
#include <string_view>
#include <vector>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

enum class UpsamplingMethod { Jakob2019, Mallett2019, Smits1999 };

// "jakob2019", "mallett2019", "smits1999" (any case). Throws InvalidArgument.
UpsamplingMethod parse_upsampling_method(std::string_view name);
std::string to_string(UpsamplingMethod method);
// "jakob2019, mallett2019 or smits1999".
std::string upsampling_method_names();

// The spectrum of linear rgb in space (upsampling_space_names()). Throws InvalidArgument for
// rgb outside [0, 1] or non-finite, an unknown space, or a space the method does not support.
SpectralDistribution rgb_to_spectrum(const Eigen::Vector3d& rgb, const std::string& space, UpsamplingMethod method);

// The spectra of many triples, one channel each, labelled by labels (by default each triple
// written "r,g,b" with up to 10 significant digits); labels.size() must equal rgb.size() when
// given. Throws as rgb_to_spectrum, naming the triple's index.
MultiSpectralDistributions rgb_to_spectra(const std::vector<Eigen::Vector3d>& rgb, const std::string& space,
                                          UpsamplingMethod method, std::vector<std::string> labels = {});

}  // namespace specshade
