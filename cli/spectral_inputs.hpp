#pragma once
// Resolving the command line's spectral arguments: sample files (or standard input, "-") or
// built-in sample sets, and illuminant names or files; with what the readers had to say.

#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "spectral/io/csv_reader.hpp"
#include "spectral/spectral_distribution.hpp"

namespace specshade::cli {

// Built-in sample sets usable in place of a file: colorchecker (BabelColor average),
// colorchecker-ohta, cri-tcs, cie224-ces.
std::vector<std::string> builtin_sample_set_names();

// How to read the samples.
struct SampleReading {
  // The samples are reflectances (or transmittances): values outside [0, 1] are reported
  // (reflectance_range.hpp), and a file that looks like percent (reflectance_range.hpp:
  // looks_like_percent) is divided by 100, with a note, unless scale is given.
  bool reflectances = true;
  std::optional<double> scale;  // every value multiplied by it (--scale 0.01 for percent)
  SpectralCsvLayout layout = SpectralCsvLayout::Auto;
};

// What the readers and the checks had to say, each "SOURCE[:LINE]: message".
struct InputDiagnostics {
  std::vector<std::string> notes;     // how the input was understood where there was a choice
  std::vector<std::string> warnings;  // what was accepted but is probably not what was meant
};

// The samples of files (CSV, CGATS or CxF: spectral_file.hpp), "-" (standard input, once)
// or built-in sets, with the readers' notes and warnings added to diagnostics. With several
// sources, each label is prefixed by "<source>:". Throws ParseError / InvalidArgument.
MultiSpectralDistributions load_samples(const std::vector<std::string>& sources, const SampleReading& reading,
                                        InputDiagnostics& diagnostics);

// An illuminant by name (illuminants.hpp) or, if name_or_file is an existing file, its column
// `column` (the only column if empty; a file with several columns then needs one). The file
// reader's notes and warnings go to diagnostics when given.
SpectralDistribution load_illuminant(const std::string& name_or_file, const std::string& column = {},
                                     InputDiagnostics* diagnostics = nullptr);

// "specshade: note: ..." and "specshade: warning: ..." lines.
void print_diagnostics(std::ostream& err, const InputDiagnostics& diagnostics);

}  // namespace specshade::cli
