#pragma once
// Reader of spectral CSV files, in the two layouts instruments and spreadsheets export:
//
//   samples as columns            wavelength_nm,dark_skin,light_skin      (colour-science's
//                                 380,0.048,0.103                          write_sds_to_csv_file,
//                                 390,0.065,0.182                          the files of data/)
//
//   samples as rows               name,380,390,400,...                     (i1Profiler, CS-2000,
//                                 dark_skin,0.048,0.065,0.064,...          most spreadsheets)
//
// The layout comes from the header: a header holding a run of at least 3 increasing
// wavelengths (380, 380nm, 380 nm, nm380, R380, SPEC_380, spectral_380; prefixed names from
// 100 nm up) means samples as rows, unless its first cell names a wavelength column
// (wavelength..., nm, lambda, λ, wl); SpectralCsvLayout forces one. In the rows layout the
// columns before the wavelengths are labels: the sample's name is the first of them named
// name, sample_name, sample, label, patch or id (in that order of preference), or else the
// first; columns after the wavelengths (L*, a*, b*, ...) are ignored, with a note.
//
// Text: separators ',', ';' or tab (delimited_text.hpp: detect_separator), fields quoted as
// RFC 4180 ("Patch A, matte"); where the separator is ';' or tab a number may use ',' as its
// decimal mark (0,048). A UTF-8 byte order mark, CRLF line ends and blank lines are fine.
// Lines starting with '#' before the header are comments; those of the form `# key: value`
// become metadata, and the keys `interpolation` and `extrapolation` set the methods of the
// result. Lines above the header that are not comments (an instrument's `Instrument,CS-2000`)
// are skipped, each `key,value` kept as metadata, with a note asking to prefix them with '#'.
// A file whose first line is already numbers has no header: its samples are named 1, 2, ...
//
// Malformed input throws ParseError naming the file, the line and what was expected.

#include <string>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace specshade {

enum class SpectralCsvLayout { Auto, SamplesAsColumns, SamplesAsRows };

// "auto", "columns", "rows"; throws InvalidArgument for another name.
SpectralCsvLayout parse_spectral_csv_layout(std::string_view name);

SpectralTable read_spectral_csv_text(std::string_view text, const std::string& source_name,
                                     SpectralCsvLayout layout = SpectralCsvLayout::Auto);
SpectralTable read_spectral_csv_file(const std::string& path, SpectralCsvLayout layout = SpectralCsvLayout::Auto);

}  // namespace specshade
