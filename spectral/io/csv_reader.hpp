#pragma once
// Reader of spectral CSV files: the first column is the wavelength in nm, then one column
// per sample, as colour-science writes them (`write_sds_to_csv_file`), and as the files in
// data/ are. Lines starting with '#' before the header are comments; those of the form
// `# key: value` become metadata, and the keys `interpolation` and `extrapolation` set the
// methods of the result. Separators: comma, semicolon or tab (from the header line).
//
// Malformed input throws ParseError naming the file, the line and what was expected.

#include <istream>
#include <string>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace specshade {

SpectralTable read_spectral_csv(std::istream& input, const std::string& source_name);
SpectralTable read_spectral_csv_text(std::string_view text, const std::string& source_name);
SpectralTable read_spectral_csv_file(const std::string& path);

}  // namespace specshade
