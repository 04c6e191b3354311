#pragma once
// Reading a spectral file whatever its format: CSV (csv_reader.hpp), CGATS.17 / ISO 28178
// (cgats_reader.hpp: ArgyllCMS .sp/.ti3/.ti1, i1Profiler exports) or CxF3 / ISO 17972-1
// (cxf_reader.hpp: i1Profiler, ColorPort and PantoneLIVE XML exports).
//
// The format comes from the extension: .csv is CSV; .sp .ti1 .ti2 .ti3 .cgats .cgt are
// CGATS; .cxf is CxF3. Otherwise (.xml, .txt, no or another extension) from the content:
// CxF3 when it is XML whose root element is CxF (cc:CxF, any prefix); CGATS when a line
// starts with BEGIN_DATA_FORMAT, END_DATA_FORMAT, BEGIN_DATA, NUMBER_OF_FIELDS or
// NUMBER_OF_SETS, or the first line with "CGATS"; else CSV.
//
// A file that cannot be read throws ParseError(path, 0, "cannot open file for reading");
// malformed content throws the ParseError of the reader.

#include <string>
#include <string_view>

#include "spectral/io/csv_reader.hpp"
#include "spectral/spectral_table.hpp"

namespace specshade {

enum class SpectralFileFormat { Csv, Cgats, Cxf };

// The format of a file named path with contents text, by the rules above.
SpectralFileFormat detect_spectral_file_format(std::string_view path, std::string_view text);

// text read as the format detected for a file named source_name; csv_layout applies to CSV.
SpectralTable read_spectral_text(std::string_view text, const std::string& source_name,
                                 SpectralCsvLayout csv_layout = SpectralCsvLayout::Auto);

SpectralTable read_spectral_file(const std::string& path, SpectralCsvLayout csv_layout = SpectralCsvLayout::Auto);

}  // namespace specshade
