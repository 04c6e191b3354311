#pragma once
// Reading a spectral file whatever its format: CSV (csv_reader.hpp) or CGATS.17 / ISO 28178
// (cgats_reader.hpp: ArgyllCMS .sp/.ti3/.ti1, i1Profiler exports).
//
// The format comes from the extension: .csv is CSV; .sp .ti1 .ti2 .ti3 .cgats .cgt are
// CGATS. Otherwise (.txt, no or another extension) from the content: CGATS when a line
// starts with BEGIN_DATA_FORMAT, END_DATA_FORMAT, BEGIN_DATA, NUMBER_OF_FIELDS or
// NUMBER_OF_SETS, or the first line with "CGATS"; else CSV.
//
// A file that cannot be read throws ParseError(path, 0, "cannot open file for reading");
// malformed content throws the ParseError of the reader.

#include <string>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace specshade {

enum class SpectralFileFormat { Csv, Cgats };

// The format of a file named path with contents text, by the rules above.
SpectralFileFormat detect_spectral_file_format(std::string_view path, std::string_view text);

// text read as the format detected for a file named source_name.
SpectralTable read_spectral_text(std::string_view text, const std::string& source_name);

SpectralTable read_spectral_file(const std::string& path);

}  // namespace specshade
