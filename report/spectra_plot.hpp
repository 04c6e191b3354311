#pragma once
// Figures of a set of measured spectra, as `specshade plot`, `colour --report` and
// `light --report` draw them: the curves (reflectance factors, or relative spectral power
// with each light scaled to its peak) with a legend of the sample names, and their
// chromaticities for the diagrams of report/chromaticity_diagram.hpp — reflectances under an
// illuminant, lights their own, CIE 1931 2° observer, 360-830 nm at 1 nm by summation.

#include <optional>
#include <string>
#include <vector>

#include "report/chromaticity_diagram.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade {

// More samples than this: the curves are drawn without a legend (it would be taller than
// the image).
inline constexpr std::size_t kSpectraPlotLegendMax = 60;

// The colour of sample k: matplotlib's tab10, as svg_plot picks it; spectra_svg_plot adds a
// dash pattern per round of ten colours so that up to 40 are told apart in the legend.
std::string spectra_plot_colour(std::size_t k);

// The curves of samples, one per channel, named labels[k]; emissive: relative spectral power.
std::string spectra_svg_plot(const MultiSpectralDistributions& samples, const std::vector<std::string>& labels,
                             bool emissive);

// The samples' chromaticities as dots coloured as in spectra_svg_plot: reflectances under
// illuminant, or lights (illuminant empty) their own.
std::vector<ChromaticitySample> spectra_chromaticities(const MultiSpectralDistributions& samples,
                                                       const std::vector<std::string>& labels,
                                                       const std::optional<SpectralDistribution>& illuminant);

// The chromaticity of the perfect diffuser under illuminant (its white), labelled
// "<name> (white)", by the summation of spectra_chromaticities.
ChromaticitySample illuminant_white(const SpectralDistribution& illuminant, const std::string& name);

}  // namespace specshade
