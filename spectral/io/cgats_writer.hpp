#pragma once
// Writer of CGATS.17 text (ANSI CGATS.17-2009, ISO 28178:2009 clause 5), laid out the way
// ArgyllCMS writes .ti3 and .sp files (spec2cie's output), so that Argyll's tools and
// cgats_reader.hpp read it back:
//
//   CTI3                                       file identifier
//
//   DESCRIPTOR "ColorChecker"                  keywords, values always quoted
//   ORIGINATOR "specshade"
//   KEYWORD "SPECTRAL_BANDS"                   declaration of a non-standard keyword
//   SPECTRAL_BANDS "36"
//   ...
//   KEYWORD "SPEC_380"                         declaration of a non-standard field name
//   ...
//   NUMBER_OF_FIELDS 41
//   BEGIN_DATA_FORMAT
//   SAMPLE_ID SAMPLE_NAME SPEC_380 ... SPEC_730 XYZ_X XYZ_Y XYZ_Z
//   END_DATA_FORMAT
//
//   NUMBER_OF_SETS 24
//   BEGIN_DATA
//   1 "dark skin" 5.5 ...
//   END_DATA
//
// Two levels. CgatsTable is any one table: identifier, keywords, field names and rows of
// strings (written quoted, a '"' inside doubled as CGATS.17 does) and numbers (written in
// the shortest form that reads back as the same double: fmt's "{}"). spectral_cgats_table
// builds the table of a set of spectra as Argyll lays it out: SAMPLE_ID 1..N, SAMPLE_NAME the
// channel labels, SPEC_<nm> fields (nm rounded to an integer, "%03d" as Argyll's xspect
// names them; the exact grid is in SPECTRAL_START_NM, SPECTRAL_END_NM and SPECTRAL_BANDS),
// the values multiplied by SPECTRAL_NORM (Argyll stores reflectance in percent with
// SPECTRAL_NORM 100), then the computed fields the caller appends (XYZ_X XYZ_Y XYZ_Z,
// LAB_L LAB_A LAB_B, ...: any names, one value per sample).
//
// Keywords and field names that are not standard CGATS.17 ones (kStandardCgatsKeywords,
// kStandardCgatsFields) are declared with KEYWORD before use, as Argyll does.
//
// Invalid tables (a name that is not a CGATS word, a string with a line break, a row of the
// wrong length, a value that is not finite) throw InvalidArgument saying which.

#include <array>
#include <ostream>
#include <string>
#include <string_view>
#include <utility>
#include <variant>
#include <vector>

#include "spectral/spectral_distribution.hpp"

namespace specshade {

// Keywords that CGATS.17 defines, written without a KEYWORD declaration.
inline constexpr auto kStandardCgatsKeywords = std::to_array<std::string_view>({
    "ORIGINATOR",          "DESCRIPTOR",         "CREATED",         "MANUFACTURER",
    "MANUFACTURE",         "PROD_DATE",          "SERIAL",          "MATERIAL",
    "INSTRUMENTATION",     "MEASUREMENT_SOURCE", "PRINT_CONDITIONS", "FILTER",
    "POLARIZATION",        "WEIGHTING_FUNCTION", "SAMPLE_BACKING",  "COMPUTATIONAL_PARAMETER"});

// Field names that CGATS.17 defines (the standard fields of Argyll's cgats library), written
// without a KEYWORD declaration. Argyll declares SAMPLE_LOC and SPEC_<nm>: they are not here.
inline constexpr auto kStandardCgatsFields = std::to_array<std::string_view>({
    "SAMPLE_ID",   "SAMPLE_NAME", "STRING",      "CMYK_C",     "CMYK_M",      "CMYK_Y",         "CMYK_K",
    "D_RED",       "D_GREEN",     "D_BLUE",      "D_VIS",      "D_MAJOR_FILTER", "RGB_R",       "RGB_G",
    "RGB_B",       "SPECTRAL_NM", "SPECTRAL_PCT", "SPECTRAL_DEC", "XYZ_X",     "XYZ_Y",          "XYZ_Z",
    "XYY_X",       "XYY_Y",       "XYY_CAPY",    "LAB_L",      "LAB_A",       "LAB_B",          "LAB_C",
    "LAB_H",       "LAB_DE",      "LAB_DE_94",   "LAB_DE_CMC", "LAB_DE_2000", "MEAN_DE",        "STDEV_X",
    "STDEV_Y",     "STDEV_Z",     "STDEV_L",     "STDEV_A",    "STDEV_B",     "STDEV_DE",       "CHI_SQD_PAR"});

// One value of a data set: a string (written quoted) or a number.
using CgatsValue = std::variant<std::string, double>;

struct CgatsTable {
  std::string identifier = "CGATS.17";  // the first line: "CTI3", "SPECT", "CGATS.17", ...
  // NAME and value, written in this order as NAME "value". A name is letters, digits and '_'.
  std::vector<std::pair<std::string, std::string>> keywords;
  std::vector<std::string> field_names;      // letters, digits, '_' and '.'; distinct
  std::vector<std::vector<CgatsValue>> rows;  // each of field_names.size() values
};

// A column computed from the spectra, appended after the spectral fields.
struct CgatsComputedField {
  std::string name;           // e.g. "XYZ_X", "LAB_L"
  std::vector<double> values;  // one per sample, in channel order
};

struct SpectralCgatsOptions {
  std::string identifier = "CTI3";
  std::string descriptor;                // DESCRIPTOR; empty: the distributions' name
  std::string originator = "specshade";  // ORIGINATOR; empty: none
  std::string created;                   // CREATED (e.g. "Sat Mar 02 14:21:07 2024"); empty: none
  double spectral_norm = 100.0;          // SPECTRAL_NORM; the values are written multiplied by it
  // Written after DESCRIPTOR, ORIGINATOR and CREATED, before the SPECTRAL_* keywords (e.g.
  // DEVICE_CLASS "OUTPUT", INSTRUMENT_TYPE_SPECTRAL "YES" for a .ti3 that colprof reads).
  std::vector<std::pair<std::string, std::string>> keywords;
  std::vector<CgatsComputedField> computed_fields;
};

// The table of samples (one set per channel) by the layout above. Throws InvalidArgument
// unless the grid is uniform (SpectralShape: resample an irregular one with aligned()) with
// wavelengths that round to distinct integers (an interval of at least 1 nm), spectral_norm
// is positive and finite, and every computed field has one value per channel.
CgatsTable spectral_cgats_table(const MultiSpectralDistributions& samples, const SpectralCgatsOptions& options = {});

void write_cgats(std::ostream& output, const CgatsTable& table);
std::string cgats_text(const CgatsTable& table);
// Throws Error("PATH: cannot open file for writing") / ("PATH: write error").
void write_cgats_file(const std::string& path, const CgatsTable& table);

}  // namespace specshade
