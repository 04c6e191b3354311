#pragma once
// Spectral upsampling of Smits (1999), "An RGB-to-spectrum conversion for reflectances",
// Journal of Graphics Tools 4(4), 11-22. Seven basis spectra (white, cyan, magenta, yellow,
// red, green, blue) on 10 bins over 380-720 nm; an RGB triple is its smallest component times
// white, plus the difference of the middle and the smallest times the secondary (cyan, magenta
// or yellow) made of the two larger components, plus the difference of the largest and the
// middle times the primary of the largest (the paper's algorithm). So white (1, 1, 1) is the
// white basis, ~1 everywhere (0.9992-1.0000), and grey is a scaled white.
//
// The bases are those of data/upsampling/smits1999_basis.csv (bin centres 380, 417.8, ..., 720
// nm); here they are interpolated linearly between bin centres to 1 nm and extended by their
// end values to 360-830 nm. Some basis values exceed 1 slightly (red 1.0149, cyan 1.0007), as
// published, so a reflectance may too. Smits fitted the bases for sRGB-like primaries; defined
// here for sRGB only.

#include <Eigen/Core>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// The seven bases as tabulated (10 bins, 380-720 nm).
const MultiSpectralDistributions& smits1999_basis();

// The Smits spectrum of rgb at 1 nm over 360-830 nm. Throws InvalidArgument for rgb outside
// [0, 1] or non-finite.
SpectralDistribution smits1999_spectrum(const Eigen::Vector3d& rgb);

}  // namespace specshade
