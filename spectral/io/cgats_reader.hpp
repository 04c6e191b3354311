#pragma once
// Reader of spectral data in the CGATS.17 text format (ANSI CGATS.17-2009, ISO 28178:2009),
// as ArgyllCMS writes it (.sp spectra, .ti3 measurements; .ti1 and .cht use the same syntax)
// and as X-Rite i1Profiler exports measurements:
//
//   CTI3                                 file identifier
//   ORIGINATOR "Argyll chartread"        keyword lines: NAME "value" or NAME value
//   KEYWORD "SPECTRAL_BANDS"             declaration of a non-standard keyword
//   SPECTRAL_BANDS "36"
//   NUMBER_OF_FIELDS 38
//   BEGIN_DATA_FORMAT
//   SAMPLE_ID SAMPLE_NAME SPEC_380 ...   field names, possibly over several lines
//   END_DATA_FORMAT
//   NUMBER_OF_SETS 24
//   BEGIN_DATA
//   1 "A1" 5.2 ...                       one set per line, whitespace-separated
//   END_DATA
//
// '#' starts a comment outside quoted strings. A file may hold several tables, each with its
// own identifier and keywords; the first table with spectral fields is read. Sets are read in
// place by the record scanner the CSV reader uses (delimited_text.hpp, blank-separated text),
// their values by the number grammar of text_input.hpp.
//
// Spectral fields are named SPEC_<nm> (Argyll), SPECTRAL_<nm>, SPECTRAL_NM<nm>,
// SPECTRAL_NM_<nm>, nm<nm> or NM_<nm> (i1Profiler), <nm> an integer or decimal wavelength;
// they may come in any order and are sorted by wavelength. SPECTRAL_START_NM,
// SPECTRAL_END_NM and SPECTRAL_BANDS, when present, must agree with the fields (to 0.5 nm:
// Argyll names 3.33 nm bands SPEC_383, SPEC_387, ...); with all three, the wavelengths are
// the exact grid they define. The SPECTRAL_NM + SPECTRAL_PCT layout (one wavelength per set)
// is not supported.
//
// Scale: values are divided by SPECTRAL_NORM when the table has it (Argyll). Otherwise, for
// reflectance or transmittance (not emission: MEAS_TYPE EMISSION/AMBIENT, DEVICE_CLASS
// DISPLAY), values above 2 mean percent: they are divided by 100 and the metadata records
// "scale: percent".
//
// The result has one channel per set, labelled by SAMPLE_NAME, else SAMPLE_ID, else "1",
// "2", ...; its metadata holds the table's keywords (ORIGINATOR, DESCRIPTOR, CREATED, ...),
// "identifier" (the file identifier) and "format: cgats". The name is DESCRIPTOR, else the
// source name.
//
// Malformed input throws ParseError naming the file, the line and what was expected.

#include <istream>
#include <string>
#include <string_view>

#include "spectral/spectral_table.hpp"

namespace specshade {

SpectralTable read_cgats(std::istream& input, const std::string& source_name);
SpectralTable read_cgats_text(std::string_view text, const std::string& source_name);
SpectralTable read_cgats_file(const std::string& path);

}  // namespace specshade
