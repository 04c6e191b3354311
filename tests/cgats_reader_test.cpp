// CGATS.17 (ISO 28178) spectral files. The files in tests/data/cgats/ imitate:
//   argyll_chartread.ti3      ArgyllCMS chartread .ti3 (CTI3; SPEC_<nm> in percent, no SPECTRAL_NORM)
//   argyll_d50.sp             ArgyllCMS .sp spectrum (SPECT; SPECTRAL_NORM 100), like ref/D50.sp
//   argyll_spotread_hires.sp  ArgyllCMS spotread -H -s .sp (3.33 nm bands named SPEC_383, SPEC_387, ...)
//   i1profiler_export.txt     X-Rite i1Profiler CGATS.17 measurement export (tabs, CRLF, nm<nm>)
// and hold N. Ohta's / BabelColor's ColorChecker and CIE D50 data from data/, so the values
// read are checked against those datasets.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <unistd.h>

#include "spectral/io/cgats_reader.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

const std::filesystem::path kCgatsFiles = std::filesystem::path(SPECSHADE_TEST_DIR) / "data" / "cgats";

std::vector<double> range_nm(double start, double end, double step) {
  std::vector<double> w;
  for (double x = start; x <= end + 1e-9; x += step) w.push_back(x);
  return w;
}

// The first `patches` channels of dataset `path` at wavelengths w, as a matrix (rows: w).
Eigen::MatrixXd dataset_values(const std::string& path, const std::vector<double>& w, Eigen::Index patches) {
  const auto& d = dataset(path).distributions;
  Eigen::MatrixXd m(static_cast<Eigen::Index>(w.size()), patches);
  for (Eigen::Index c = 0; c < patches; ++c)
    for (std::size_t r = 0; r < w.size(); ++r) {
      const auto it = std::find(d.wavelengths_nm().begin(), d.wavelengths_nm().end(), w[r]);
      EXPECT_NE(it, d.wavelengths_nm().end()) << w[r];
      m(static_cast<Eigen::Index>(r), c) = d.values()(it - d.wavelengths_nm().begin(), c);
    }
  return m;
}

ParseError cgats_parse_error(std::string_view text) {
  try {
    read_cgats_text(text, "inline.ti3");
  } catch (const ParseError& e) {
    return e;
  }
  ADD_FAILURE() << "no ParseError for\n" << text;
  return ParseError("inline.ti3", 0, "no error");
}

TEST(CgatsReader, ArgyllChartreadTi3InPercent) {
  const SpectralTable t = read_cgats_file((kCgatsFiles / "argyll_chartread.ti3").string());
  const auto& d = t.distributions;
  EXPECT_EQ(d.wavelengths_nm(), range_nm(380, 730, 10));
  EXPECT_EQ(d.labels(), (std::vector<std::string>{"1", "2", "3", "4", "5", "6"}));  // SAMPLE_ID, not SAMPLE_LOC
  // Percent (values up to 100, no SPECTRAL_NORM) scaled to reflectance factors.
  EXPECT_EQ(t.metadata_value("scale"), "percent");
  EXPECT_TRUE(d.values().isApprox(dataset_values("reflectances/colorchecker_ohta.csv", d.wavelengths_nm(), 6), 1e-12));
  EXPECT_DOUBLE_EQ(d.channel("1")(380.0), 0.048);  // dark skin, "4.8000" in the file
  EXPECT_EQ(t.metadata_value("format"), "cgats");
  EXPECT_EQ(t.metadata_value("identifier"), "CTI3");
  EXPECT_EQ(t.metadata_value("ORIGINATOR"), "Argyll chartread");
  EXPECT_EQ(t.metadata_value("CREATED"), "Sat Mar 02 14:21:07 2024");
  EXPECT_EQ(t.metadata_value("DEVICE_CLASS"), "OUTPUT");
  EXPECT_EQ(t.metadata_value("SPECTRAL_BANDS"), "36");
  EXPECT_FALSE(t.metadata_value("KEYWORD").has_value());
  EXPECT_EQ(d.name(), "Argyll Calibration Target chart information 3");  // DESCRIPTOR
  EXPECT_EQ(d.interpolation(), Interpolation::Auto);
}

TEST(CgatsReader, I1ProfilerExportWithTabsAndCrlf) {
  const SpectralTable t = read_cgats_file((kCgatsFiles / "i1profiler_export.txt").string());
  const auto& d = t.distributions;
  EXPECT_EQ(d.wavelengths_nm(), range_nm(380, 730, 10));
  // SAMPLE_NAME is preferred to SampleID.
  EXPECT_EQ(d.labels(), (std::vector<std::string>{"A1", "A2", "A3", "A4", "A5", "A6"}));
  EXPECT_FALSE(t.metadata_value("scale").has_value());  // already 0-1
  EXPECT_TRUE(
      d.values().isApprox(dataset_values("reflectances/colorchecker_babelcolor_avg.csv", d.wavelengths_nm(), 6), 1e-12));
  EXPECT_EQ(t.metadata_value("identifier"), "CGATS.17");
  EXPECT_EQ(t.metadata_value("FileCreatedBy"), "i1Profiler 3.8.1.19214");
  EXPECT_EQ(t.metadata_value("DEVCALSTD"), "XRGA");
  // Tabs inside a quoted value are kept; no '\r' from the CRLF line ends.
  EXPECT_EQ(t.metadata_value("MEASUREMENT_SOURCE"), "Illumination=D50\tObserverAngle=2\tWhiteBase=Abs\tFilter=No");
  EXPECT_EQ(t.metadata_value("FORMAT_VERSION"), "1");
  EXPECT_EQ(d.name(), t.source);  // no DESCRIPTOR
}

TEST(CgatsReader, ArgyllSpDividesBySpectralNorm) {
  const SpectralTable t = read_cgats_file((kCgatsFiles / "argyll_d50.sp").string());
  const auto& d = t.distributions;
  EXPECT_EQ(d.wavelengths_nm(), range_nm(300, 830, 5));
  ASSERT_EQ(d.channel_count(), 1u);
  EXPECT_EQ(d.labels().front(), "1");
  EXPECT_EQ(t.metadata_value("SPECTRAL_NORM"), "100.000000");
  EXPECT_FALSE(t.metadata_value("scale").has_value());
  EXPECT_DOUBLE_EQ(d.channel(0)(560.0), 1.0);  // S(560 nm) = 100 / SPECTRAL_NORM
  EXPECT_TRUE((d.values() * 100.0).isApprox(dataset_values("illuminants/cie_d50.csv", d.wavelengths_nm(), 1), 1e-9));
  EXPECT_EQ(t.metadata_value("identifier"), "SPECT");
}

TEST(CgatsReader, RoundedFieldNamesTakeTheExactKeywordGrid) {
  const SpectralTable t = read_cgats_file((kCgatsFiles / "argyll_spotread_hires.sp").string());
  const auto& w = t.distributions.wavelengths_nm();
  ASSERT_EQ(w.size(), 106u);
  EXPECT_EQ(w.front(), 380.0);
  EXPECT_NEAR(w[1], 380.0 + 350.0 / 105.0, 1e-12);  // field SPEC_383
  EXPECT_NEAR(w[2], 380.0 + 700.0 / 105.0, 1e-12);  // field SPEC_387
  EXPECT_EQ(w.back(), 730.0);
  ASSERT_TRUE(t.distributions.shape().has_value());
  EXPECT_NEAR(t.distributions.shape()->interval_nm, 10.0 / 3.0, 1e-12);
  EXPECT_NEAR(t.distributions.values()(0, 0), 0.153, 1e-9);  // Ohta white 9.5 at 380 nm
}

// A header keyword that contradicts the field names (as in GTIPlus.sp, Office.sp and Trulux.sp
// that ArgyllCMS ships): the fields' own wavelengths are read, and a warning names the file,
// the keyword's line and the contradiction.
TEST(CgatsReader, KeywordsContradictingTheFieldNamesWarnAndTheNamesAreUsed) {
  const std::vector<double> expected{400, 410, 420, 430};
  for (const auto& [file, line, message] :
       {std::tuple{"keywords_contradict_spectral_bands.sp", 9, "SPECTRAL_BANDS is 36 but the data format has 4 spectral fields"},
        std::tuple{"keywords_contradict_spectral_start_nm.sp", 11,
                   "SPECTRAL_START_NM is 380 but the spectral fields start at 400 nm ('SPEC_400')"},
        std::tuple{"keywords_contradict_spectral_end_nm.sp", 13,
                   "SPECTRAL_END_NM is 730 but the spectral fields end at 430 nm ('SPEC_430')"}}) {
    const std::string path = (kCgatsFiles / file).string();
    const SpectralTable t = read_cgats_file(path);
    EXPECT_EQ(t.distributions.wavelengths_nm(), expected) << file;
    EXPECT_NEAR(t.distributions.values()(0, 0), 0.87102, 1e-12) << file;  // 87.102 / SPECTRAL_NORM 100
    ASSERT_EQ(t.warnings.size(), 1u) << file;
    EXPECT_EQ(t.warnings[0], path + ":" + std::to_string(line) + ": " + message +
                                 "; the wavelengths of the field names are used");
  }
  // Keywords that agree give no warning.
  EXPECT_TRUE(read_cgats_file((kCgatsFiles / "argyll_spotread_hires.sp").string()).warnings.empty());
}

// Every spectral file of Debian's argyll package (/usr/share/color/argyll/ref/, installed by
// .ci/install-test-dependencies) reads, on a copy made here: finite values on strictly
// increasing wavelengths, one per SPEC_ field; the three files whose headers contradict their
// field names read from the names, with a warning.
TEST(CgatsReader, EverySpectralFileArgyllShipsReads) {
  const std::filesystem::path ref = "/usr/share/color/argyll/ref";
  ASSERT_TRUE(std::filesystem::is_directory(ref)) << ref << " is missing: install Debian's argyll package";
  const std::filesystem::path copies = std::filesystem::temp_directory_path() / ("specshade_argyll_" + std::to_string(::getpid()));
  std::filesystem::create_directories(copies);
  std::size_t files = 0;
  for (const auto& entry : std::filesystem::directory_iterator(ref)) {
    std::ifstream in(entry.path(), std::ios::binary);
    std::stringstream text;
    text << in.rdbuf();
    const std::string contents = text.str();
    if (contents.find("BEGIN_DATA_FORMAT") == std::string::npos || contents.find("SPEC_") == std::string::npos) continue;
    std::size_t spectral_fields = 0;
    {
      const auto begin = contents.find("BEGIN_DATA_FORMAT"), end = contents.find("END_DATA_FORMAT", begin + 17);
      std::istringstream names(contents.substr(begin + 17, end - begin - 17));
      for (std::string name; names >> name;) spectral_fields += name.rfind("SPEC_", 0) == 0 ? 1 : 0;
    }
    const std::filesystem::path copy = copies / entry.path().filename();
    std::filesystem::copy_file(entry.path(), copy, std::filesystem::copy_options::overwrite_existing);
    ++files;
    const std::string name = entry.path().filename().string();
    SpectralTable t;
    ASSERT_NO_THROW(t = read_cgats_file(copy.string())) << name;
    const auto& w = t.distributions.wavelengths_nm();
    EXPECT_EQ(w.size(), spectral_fields) << name;
    EXPECT_TRUE(std::is_sorted(w.begin(), w.end()) && std::adjacent_find(w.begin(), w.end()) == w.end()) << name;
    EXPECT_TRUE(t.distributions.values().allFinite()) << name;
    const bool contradicts = name == "GTIPlus.sp" || name == "Office.sp" || name == "Trulux.sp";
    EXPECT_EQ(!t.warnings.empty(), contradicts) << name << ": " << (t.warnings.empty() ? "" : t.warnings[0]);
    if (name == "GTIPlus.sp") {
      EXPECT_EQ(w.size(), 40u);
      EXPECT_EQ(w.front(), 340.0);
    }
    if (name == "Office.sp" || name == "Trulux.sp") {
      EXPECT_EQ(w.front(), 355.0) << name;
    }
  }
  std::filesystem::remove_all(copies);
  EXPECT_GE(files, 24u);  // argyll 2.3.1 ships 24 .sp files with SPEC_ fields
}

TEST(CgatsReader, SpectralFieldNamesInAnyOrder) {
  const SpectralTable t = read_cgats_text(
      "CGATS.17\n"
      "NUMBER_OF_FIELDS 8\n"
      "BEGIN_DATA_FORMAT SAMPLE_ID\n"  // field names on the BEGIN_DATA_FORMAT line, then over several lines
      "nm420 SPECTRAL_NM_410 SPECTRAL_NM400\n"
      "SPEC_430 NM_402.5 spectral_440 LAB_L\n"
      "END_DATA_FORMAT\n"
      "BEGIN_DATA\n"
      "7 0.42 0.41 0.40 0.43 0.4025 0.44 50\n"
      "8 0.52 0.51 0.50 0.53 0.5025 0.54 60\n"
      "END_DATA\n",
      "variants.cgats");
  EXPECT_EQ(t.distributions.wavelengths_nm(), (std::vector<double>{400, 402.5, 410, 420, 430, 440}));
  EXPECT_EQ(t.distributions.labels(), (std::vector<std::string>{"7", "8"}));
  for (Eigen::Index r = 0; r < 6; ++r) {
    const double nm = t.distributions.wavelengths_nm()[static_cast<std::size_t>(r)];
    EXPECT_DOUBLE_EQ(t.distributions.values()(r, 0), nm / 1000.0) << nm;
    EXPECT_DOUBLE_EQ(t.distributions.values()(r, 1), nm / 1000.0 + 0.1) << nm;
  }
}

TEST(CgatsReader, FirstTableWithSpectralFieldsIsRead) {
  const std::string text =
      "CTI1\n"
      "DESCRIPTOR \"device values\"\n"
      "NUMBER_OF_FIELDS 4\n"
      "BEGIN_DATA_FORMAT\nSAMPLE_ID RGB_R RGB_G RGB_B\nEND_DATA_FORMAT\n"
      "NUMBER_OF_SETS 2\n"
      "BEGIN_DATA\n1 100 100 100\n2 0 0 0\nEND_DATA\n"
      "CTI3\n"
      "ORIGINATOR \"Argyll dispread\"\n"
      "NUMBER_OF_FIELDS 3\n"
      "BEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_500 SPEC_600\nEND_DATA_FORMAT\n"
      "NUMBER_OF_SETS 2\n"
      "BEGIN_DATA\nW 0.9 0.8\nK 0.01 0.02\nEND_DATA\n"
      "CAL\n"  // later tables are not read: this one is never closed
      "BEGIN_DATA_FORMAT\nRGB_I RGB_R\n";
  const SpectralTable t = read_cgats_text(text, "tables.ti3");
  EXPECT_EQ(t.distributions.labels(), (std::vector<std::string>{"W", "K"}));
  EXPECT_EQ(t.distributions.wavelengths_nm(), (std::vector<double>{500, 600}));
  EXPECT_EQ(t.metadata_value("identifier"), "CTI3");
  EXPECT_EQ(t.metadata_value("ORIGINATOR"), "Argyll dispread");
  EXPECT_FALSE(t.metadata_value("DESCRIPTOR").has_value());  // the first table's keyword
  // Structural errors in an earlier, non-spectral table are still reported.
  std::string bad = text;
  bad.replace(bad.find("2 0 0 0"), 7, "2 0 0");
  const ParseError e = cgats_parse_error(bad);
  EXPECT_EQ(e.line(), 10u);
  EXPECT_NE(e.message().find("set 2 has 3 values; expected 4"), std::string::npos) << e.what();
}

TEST(CgatsReader, QuotedStringsCommentsAndKeywordValues) {
  const SpectralTable t = read_cgats_text(
      "# written by hand\n"
      "IT8.7/2   # identifier with a comment\n"
      "ORIGINATOR \"say \"\"cheese\"\" # not a comment\"\n"
      "CREATED 2024-03-02   # unquoted value\n"
      "SERIAL\n"  // a keyword without value
      "NUMBER_OF_FIELDS 3\n"
      "BEGIN_DATA_FORMAT\n"
      "SAMPLE_NAME\tSPEC_400\tSPEC_410\n"
      "END_DATA_FORMAT\n"
      "BEGIN_DATA\n"
      "\"patch one\" 0.25 0.5 # first\n"
      "\"\" 0.75 1.0\n"  // an empty name: numbered
      "END_DATA\n",
      "quoted.cgats");
  EXPECT_EQ(t.metadata_value("identifier"), "IT8.7/2");
  EXPECT_EQ(t.metadata_value("ORIGINATOR"), "say \"cheese\" # not a comment");
  EXPECT_EQ(t.metadata_value("CREATED"), "2024-03-02");
  EXPECT_EQ(t.metadata_value("SERIAL"), "");
  EXPECT_EQ(t.distributions.labels(), (std::vector<std::string>{"patch one", "2"}));
  EXPECT_EQ(t.distributions.values()(1, 1), 1.0);
}

TEST(CgatsReader, ScaleOfValues) {
  const auto read = [](const std::string& keywords, const std::string& row) {
    return read_cgats_text("SPECT\n" + keywords +
                               "BEGIN_DATA_FORMAT\nSPEC_500 SPEC_510\nEND_DATA_FORMAT\nBEGIN_DATA\n" + row + "\nEND_DATA\n",
                           "scale.sp");
  };
  // Reflectance up to 2 (fluorescent whites exceed 1) is taken as it is.
  const SpectralTable fluorescent = read("", "1.2 1.9");
  EXPECT_EQ(fluorescent.distributions.values()(1, 0), 1.9);
  EXPECT_FALSE(fluorescent.metadata_value("scale").has_value());
  // Above 2 without SPECTRAL_NORM: percent.
  const SpectralTable percent = read("", "45 90");
  EXPECT_DOUBLE_EQ(percent.distributions.values()(1, 0), 0.9);
  EXPECT_EQ(percent.metadata_value("scale"), "percent");
  // SPECTRAL_NORM always applies, whatever the values.
  EXPECT_DOUBLE_EQ(read("SPECTRAL_NORM \"1.000000\"\n", "45 90").distributions.values()(1, 0), 90.0);
  EXPECT_DOUBLE_EQ(read("SPECTRAL_NORM 50\n", "1 1.5").distributions.values()(1, 0), 0.03);
  // Emission is not a percentage.
  for (const std::string kw : {"MEAS_TYPE \"EMISSION\"\n", "MEAS_TYPE \"AMBIENT\"\n", "DEVICE_CLASS \"DISPLAY\"\n"}) {
    const SpectralTable emission = read(kw, "45 90");
    EXPECT_EQ(emission.distributions.values()(1, 0), 90.0) << kw;
    EXPECT_FALSE(emission.metadata_value("scale").has_value()) << kw;
  }
}

TEST(CgatsReader, SampleLabels) {
  const auto labels = [](const std::string& fields, const std::string& rows) {
    const std::size_t n = std::count(fields.begin(), fields.end(), ' ') + 1;
    return read_cgats_text("CGATS.17\nNUMBER_OF_FIELDS " + std::to_string(n) + "\nBEGIN_DATA_FORMAT\n" + fields +
                               "\nEND_DATA_FORMAT\nBEGIN_DATA\n" + rows + "END_DATA\n",
                           "labels.cgats")
        .distributions.labels();
  };
  using L = std::vector<std::string>;
  EXPECT_EQ(labels("SAMPLE_ID SAMPLE_NAME SPEC_500", "1 red 0.5\n2 green 0.6\n"), (L{"red", "green"}));
  EXPECT_EQ(labels("SAMPLE_ID SPEC_500", "A01 0.5\nA02 0.6\n"), (L{"A01", "A02"}));
  EXPECT_EQ(labels("SAMPLE_LOC SPEC_500", "A01 0.5\nA02 0.6\n"), (L{"1", "2"}));
  EXPECT_EQ(labels("SPEC_500", "0.5\n0.6\n0.7\n"), (L{"1", "2", "3"}));
}

TEST(CgatsReader, StreamTextAndFileAgree) {
  const std::string path = (kCgatsFiles / "argyll_chartread.ti3").string();
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const SpectralTable from_text = read_cgats_text(text.str(), "copy.ti3");
  std::istringstream stream(text.str());
  const SpectralTable from_stream = read_cgats(stream, "copy.ti3");
  const SpectralTable from_file = read_cgats_file(path);
  EXPECT_EQ(from_text.source, "copy.ti3");
  EXPECT_EQ(from_file.source, path);
  EXPECT_EQ(from_text.distributions.values(), from_file.distributions.values());
  EXPECT_EQ(from_stream.distributions.values(), from_file.distributions.values());
  EXPECT_EQ(from_text.metadata, from_file.metadata);
}

// The number rule of text_input.hpp, the same for CSV (tests/csv_reader_test.cpp).
TEST(CgatsReader, NonFiniteAndOutOfRangeValues) {
  const auto message_for = [](const std::string& value) {
    return cgats_parse_error("CTI3\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\n1 " + value +
                       "\nEND_DATA\n")
        .message();
  };
  for (const std::string value : {"nan", "-Infinity", "+INF", "1.#INF", "-1.#IND", "1.#QNAN", "nan(ind)"})
    EXPECT_EQ(message_for(value), "set 1, field 'SPEC_400': '" + value + "' is not a finite number");
  for (const std::string value : {"1e999", "-1e400", "1e-400"})
    EXPECT_EQ(message_for(value), "set 1, field 'SPEC_400': expected a number, found '" + value +
                                      "', beyond the range of double");
  for (const std::string value : {"+-inf", "1.#", "nan(", "0x1p3"})
    EXPECT_EQ(message_for(value), "set 1, field 'SPEC_400': expected a number, found '" + value + "'");
  // Emission values are not rescaled: the subnormal is read as it is written.
  const SpectralTable subnormal = read_cgats_text(
      "CTI3\nMEAS_TYPE EMISSION\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400 SPEC_410\nEND_DATA_FORMAT\nBEGIN_DATA\n1 4.9e-324 0\n"
      "END_DATA\n",
      "subnormal.ti3");
  EXPECT_EQ(subnormal.distributions.values()(0, 0), std::numeric_limits<double>::denorm_min());
}

// Sets of plain fields are read in place, the others tokenized: both give the same table.
// Here each set is written twice, the second time so that it is tokenized (no blank after a
// quoted string, or a doubled quote in one).
TEST(CgatsReader, SetsReadInPlaceAndTokenizedAgree) {
  const auto read = [](const std::string& sets) {
    return read_cgats_text("CTI3\nBEGIN_DATA_FORMAT\nSAMPLE_ID SAMPLE_NAME SPEC_410 SPEC_400 LAB_L\nEND_DATA_FORMAT\n"
                           "BEGIN_DATA\n" + sets + "END_DATA\n",
                           "sets.ti3");
  };
  const SpectralTable in_place = read(
      "1 \"red\" 0.25 +.5 n/a\r\n"
      "2\tgreen\t1e-1\t2.5E-1 50   # a comment\n"
      "\n"
      "3 \"\" 4.9e-324 -0 \"END_DATA\"\n");
  const SpectralTable tokenized = read(
      "1 \"red\"0.25 +.5 n/a\r\n"
      "\"2\"green\t1e-1\t2.5E-1 50   # a comment\n"
      "\n"
      "3 \"\"\"\" 4.9e-324 -0 \"END_DATA\"\n");
  EXPECT_EQ(in_place.distributions.wavelengths_nm(), (std::vector<double>{400, 410}));
  EXPECT_EQ(in_place.distributions.labels(), (std::vector<std::string>{"red", "green", "3"}));
  EXPECT_EQ(tokenized.distributions.labels(), (std::vector<std::string>{"red", "green", "\""}));
  EXPECT_EQ(in_place.distributions.values(), tokenized.distributions.values());
  EXPECT_EQ(in_place.distributions.values()(0, 0), 0.5);  // SPEC_400, the fourth field
  EXPECT_EQ(in_place.distributions.values()(1, 1), 0.1);
  EXPECT_EQ(in_place.distributions.values()(1, 2), std::numeric_limits<double>::denorm_min());
  EXPECT_TRUE(std::signbit(in_place.distributions.values()(0, 2)));
}

// A value that is not a number is reported after the table's structure is read (a wrong count
// of values later in the table comes first), and in a set by wavelength, not by column.
TEST(CgatsReader, BadValuesAreReportedByWavelengthAfterTheStructure) {
  const std::string head = "CTI3\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_410 SPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\n";
  EXPECT_EQ(cgats_parse_error(head + "1 0.1 0.2\n2 abc x7\n3 y z\nEND_DATA\n").message(),
            "set 2, field 'SPEC_400': expected a number, found 'x7'");
  EXPECT_EQ(cgats_parse_error(head + "1 0.1 0.2\n2 abc x7\n3 y z\nEND_DATA\n").line(), 7u);
  const ParseError structure = cgats_parse_error(head + "1 nan 0.2\n2 0.1 0.2\n3 0.1\nEND_DATA\n");
  EXPECT_EQ(structure.line(), 8u);
  EXPECT_EQ(structure.message().rfind("set 3 has 2 values; expected 3", 0), 0u) << structure.what();
  EXPECT_EQ(cgats_parse_error("CTI3\nNUMBER_OF_SETS 3\n" + head.substr(5) + "1 nan 0.2\nEND_DATA\n").line(), 2u);
}

TEST(CgatsReader, ErrorsNameFileLineAndExpectation) {
  const ParseError e = cgats_parse_error(
      "CTI3\nNUMBER_OF_FIELDS 2\nBEGIN_DATA_FORMAT\nSAMPLE_ID SPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\n1 0.5\n2 abc\nEND_DATA\n");
  EXPECT_EQ(e.file(), "inline.ti3");
  EXPECT_EQ(e.line(), 8u);
  EXPECT_STREQ(e.what(), "inline.ti3:8: set 2, field 'SPEC_400': expected a number, found 'abc'");
  try {
    read_cgats_file((kCgatsFiles / "missing.ti3").string());
    FAIL() << "no exception";
  } catch (const ParseError& missing) {
    EXPECT_EQ(missing.line(), 0u);
    EXPECT_EQ(missing.message(), "cannot open file for reading");
  }
}

}  // namespace
}  // namespace specshade
