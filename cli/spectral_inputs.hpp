#pragma once
// Resolving the command line's spectral arguments: sample files or built-in sample sets, and
// illuminant names or files.

#include <string>
#include <vector>

#include "spectral/spectral_distribution.hpp"

namespace specshade::cli {

// Built-in sample sets usable in place of a file: colorchecker (BabelColor average),
// colorchecker-ohta, cri-tcs.
std::vector<std::string> builtin_sample_set_names();

// The samples of a file (CSV or CGATS, by spectral_file.hpp) or a built-in set. With several
// sources, each label is prefixed by "<source>:". Throws ParseError / InvalidArgument.
// With reflectance_warnings, the samples are reflectances: a source with values outside
// [0, 1] adds "SOURCE: values above 1 (max ...)..." (spectral/reflectance_range.hpp).
// With file_warnings, what the file readers accepted but warned about ("FILE:LINE: ...",
// SpectralTable::warnings) is added to it.
MultiSpectralDistributions load_samples(const std::vector<std::string>& sources,
                                        std::vector<std::string>* reflectance_warnings = nullptr,
                                        std::vector<std::string>* file_warnings = nullptr);

// An illuminant by name (illuminants.hpp) or, if name_or_file is an existing file, its column
// `column` (the only column if empty; a file with several columns then needs one). The file
// reader's warnings go to file_warnings when given.
SpectralDistribution load_illuminant(const std::string& name_or_file, const std::string& column = {},
                                     std::vector<std::string>* file_warnings = nullptr);

}  // namespace specshade::cli
