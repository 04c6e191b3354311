// Spectral CSV files (colour-science's write_sds_to_csv_file layout, as in data/): the good
// variants in tests/data/csv/ and, for both readers, the malformed inputs of
// tests/data/malformed/, each with the line and message it must be reported with.
#include <gtest/gtest.h>

#include "malformed_inputs.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "spectral/io/csv_reader.hpp"
#include "spectral/errors.hpp"
#include "spectral/io/spectral_file.hpp"

namespace specshade {
namespace {

const std::filesystem::path kTestData = std::filesystem::path(SPECSHADE_TEST_DIR) / "data";

std::string csv_path(const std::string& name) { return (kTestData / "csv" / name).string(); }

// The first rows of N. Ohta's dark skin and light skin (data/reflectances/colorchecker_ohta.csv),
// every 20 nm from 380 nm, which the files in tests/data/csv/ hold.
const std::vector<double> kDarkSkin{0.048, 0.065, 0.064, 0.055, 0.052, 0.054, 0.061, 0.070, 0.076, 0.087, 0.115,
                                    0.138, 0.154, 0.173, 0.204, 0.242, 0.282, 0.334, 0.409, 0.462, 0.421};
const std::vector<double> kLightSkin{0.103, 0.182, 0.201, 0.212, 0.240, 0.282, 0.301, 0.322, 0.292, 0.295, 0.358,
                                     0.494, 0.550, 0.574, 0.605, 0.652, 0.713, 0.762, 0.791, 0.801, 0.734};

void expect_ohta_pair(const SpectralTable& table, const std::vector<std::string>& labels) {
  const auto& d = table.distributions;
  ASSERT_EQ(d.size(), 21u) << table.source;
  ASSERT_EQ(d.channel_count(), 2u) << table.source;
  EXPECT_EQ(d.labels(), labels) << table.source;
  EXPECT_EQ(d.wavelengths_nm().front(), 380.0);
  EXPECT_EQ(d.wavelengths_nm().back(), 780.0);
  ASSERT_TRUE(d.shape().has_value());
  EXPECT_EQ(d.shape()->interval_nm, 20.0);
  for (std::size_t i = 0; i < 21; ++i) {
    EXPECT_DOUBLE_EQ(d.values()(static_cast<Eigen::Index>(i), 0), kDarkSkin[i]) << table.source << " row " << i;
    EXPECT_DOUBLE_EQ(d.values()(static_cast<Eigen::Index>(i), 1), kLightSkin[i]) << table.source << " row " << i;
  }
}

TEST(CsvReader, ColourScienceLayoutWithMetadata) {
  const SpectralTable table = read_spectral_csv_file(csv_path("colour_science.csv"));
  expect_ohta_pair(table, {"dark_skin", "light_skin"});
  EXPECT_EQ(table.metadata_value("kind"), "reflectance");
  EXPECT_EQ(table.metadata_value("title"), "ColorChecker dark skin and light skin (N. Ohta), every 20 nm");
  EXPECT_EQ(table.distributions.name(), *table.metadata_value("title"));
  EXPECT_EQ(table.distributions.interpolation(), Interpolation::Linear);
  EXPECT_EQ(table.distributions.extrapolation(), Extrapolation::Zero);
  EXPECT_EQ(table.source, csv_path("colour_science.csv"));
  // Linear interpolation (from the metadata) between the 20 nm rows.
  EXPECT_DOUBLE_EQ(table.distributions.channel("dark_skin")(390.0), (0.048 + 0.065) / 2);
}

TEST(CsvReader, CrlfLineEndingsAndByteOrderMark) {
  const SpectralTable table = read_spectral_csv_file(csv_path("crlf_bom.csv"));
  expect_ohta_pair(table, {"dark_skin", "light_skin"});
  EXPECT_EQ(table.metadata_value("kind"), "reflectance");  // no '\r' left on values
  EXPECT_EQ(table.metadata_value("title"), "ColorChecker dark skin and light skin (N. Ohta), every 20 nm");
}

TEST(CsvReader, SemicolonAndTabSeparators) {
  expect_ohta_pair(read_spectral_csv_file(csv_path("semicolon.csv")), {"dark_skin", "light_skin"});
  expect_ohta_pair(read_spectral_csv_file(csv_path("tab_separated.tsv")), {"dark_skin", "light_skin"});
}

TEST(CsvReader, ExponentNotation) {
  // 3.80e+02, 4.00e2, 4.8000E-02, 103.000e-3, ...
  expect_ohta_pair(read_spectral_csv_file(csv_path("exponent.csv")), {"dark_skin", "light_skin"});
}

TEST(CsvReader, SingleSample) {
  const SpectralTable table = read_spectral_csv_file(csv_path("single_sample.csv"));
  ASSERT_EQ(table.distributions.channel_count(), 1u);
  EXPECT_EQ(table.distributions.labels().front(), "white_9.5");
  EXPECT_EQ(table.distributions.size(), 21u);
  EXPECT_DOUBLE_EQ(table.distributions.values()(0, 0), 0.153);
  EXPECT_DOUBLE_EQ(table.distributions.values()(20, 0), 0.879);
}

TEST(CsvReader, HeaderlessColumnsAreNumbered) {
  const SpectralTable table = read_spectral_csv_file(csv_path("headerless.csv"));
  expect_ohta_pair(table, {"1", "2"});
  EXPECT_TRUE(table.metadata.empty());  // "# no header row: ..." has a space before ':'
}

TEST(CsvReader, TextAndStreamAgreeWithFile) {
  std::ifstream in(csv_path("colour_science.csv"), std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  const SpectralTable from_text = read_spectral_csv_text(text.str(), "inline.csv");
  EXPECT_EQ(from_text.source, "inline.csv");
  expect_ohta_pair(from_text, {"dark_skin", "light_skin"});
}

TEST(CsvReader, SignedNumbers) {
  const SpectralTable table = read_spectral_csv_text("wavelength_nm,a\n+400,-0.5\n410,+0.25\n", "signs.csv");
  EXPECT_EQ(table.distributions.wavelengths_nm(), (std::vector<double>{400, 410}));
  EXPECT_EQ(table.distributions.values()(0, 0), -0.5);
  EXPECT_EQ(table.distributions.values()(1, 0), 0.25);
  EXPECT_THROW(read_spectral_csv_text("wavelength_nm,a\n400,+-0.5\n", "signs.csv"), ParseError);
}

// The number rule of text_input.hpp, the same for CGATS (tests/cgats_reader_test.cpp): every
// spelling of NaN and infinity, MSVC's included, is "not a finite number"; a value beyond
// double is out of range; a subnormal is a number.
TEST(CsvReader, NonFiniteAndOutOfRangeCells) {
  const auto message_for = [](const std::string& cell) {
    try {
      read_spectral_csv_text("wavelength_nm,a\n400," + cell + "\n", "cells.csv");
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), 2u) << cell;
      return e.message();
    }
    ADD_FAILURE() << cell << ": read without error";
    return std::string();
  };
  for (const std::string cell : {"nan", "-Infinity", "+INF", "1.#INF", "-1.#IND", "1.#QNAN", "nan(ind)"})
    EXPECT_EQ(message_for(cell), "column 'a': '" + cell + "' is not a finite number");
  for (const std::string cell : {"1e999", "-1e400", "1e-400"})
    EXPECT_EQ(message_for(cell), "column 'a': expected a number, found '" + cell + "', beyond the range of double");
  for (const std::string cell : {"+-inf", "1.#", "nan(", "0x1p3"})
    EXPECT_EQ(message_for(cell), "column 'a': expected a number, found '" + cell + "'");
  const SpectralTable subnormal = read_spectral_csv_text("wavelength_nm,a\n400,4.9e-324\n410,0\n", "cells.csv");
  EXPECT_EQ(subnormal.distributions.values()(0, 0), std::numeric_limits<double>::denorm_min());
}

TEST(CsvReader, NonexistentFile) {
  const std::string path = (kTestData / "csv" / "no_such_file.csv").string();
  try {
    read_spectral_csv_file(path);
    FAIL() << "no exception";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.file(), path);
    EXPECT_EQ(e.line(), 0u);
    EXPECT_EQ(std::string(e.what()), path + ": cannot open file for reading");
  }
  // A directory is not a file to read (read_text_file of text_input.hpp).
  try {
    read_spectral_csv_file((kTestData / "csv").string());
    FAIL() << "no exception for a directory";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.message(), "cannot open file for reading");
  }
}

// ---------------------------------------------------------------------------------------
// read_spectral_file: format detection, and every malformed input of tests/data/malformed/.

TEST(SpectralFile, DetectsFormatByExtensionThenContent) {
  const std::string cgats = "CGATS.17\nBEGIN_DATA_FORMAT\nSPEC_400\nEND_DATA_FORMAT\nBEGIN_DATA\n1\nEND_DATA\n";
  const std::string csv = "# title: t\nwavelength_nm,a\n400,1\n";
  EXPECT_EQ(detect_spectral_file_format("a.csv", cgats), SpectralFileFormat::Csv);
  EXPECT_EQ(detect_spectral_file_format("A.CSV", ""), SpectralFileFormat::Csv);
  for (const char* name : {"a.sp", "a.ti3", "a.ti1", "a.cgats", "a.CGT"})
    EXPECT_EQ(detect_spectral_file_format(name, csv), SpectralFileFormat::Cgats) << name;
  EXPECT_EQ(detect_spectral_file_format("a.txt", cgats), SpectralFileFormat::Cgats);
  EXPECT_EQ(detect_spectral_file_format("a.txt", csv), SpectralFileFormat::Csv);
  EXPECT_EQ(detect_spectral_file_format("measurement", cgats), SpectralFileFormat::Cgats);
  EXPECT_EQ(detect_spectral_file_format("measurement", csv), SpectralFileFormat::Csv);
  // Structure keywords other than BEGIN_DATA_FORMAT, and a comment mentioning one, which is no evidence.
  EXPECT_EQ(detect_spectral_file_format("m.dat", "ORIGINATOR x\nNUMBER_OF_SETS 2\n"), SpectralFileFormat::Cgats);
  EXPECT_EQ(detect_spectral_file_format("m.dat", "# BEGIN_DATA_FORMAT\n400,1\n"), SpectralFileFormat::Csv);
  EXPECT_EQ(detect_spectral_file_format("m.dat", "\xEF\xBB\xBF" "CGATS.17\n"), SpectralFileFormat::Cgats);
}

TEST(SpectralFile, ReadsCsvAndCgatsFiles) {
  const SpectralTable csv = read_spectral_file(csv_path("colour_science.csv"));
  EXPECT_EQ(csv.metadata_value("kind"), "reflectance");
  EXPECT_FALSE(csv.metadata_value("format").has_value());
  const SpectralTable tsv = read_spectral_file(csv_path("tab_separated.tsv"));  // unknown extension: content
  EXPECT_EQ(tsv.distributions.channel_count(), 2u);
  const SpectralTable i1 = read_spectral_file((kTestData / "cgats" / "i1profiler_export.txt").string());
  EXPECT_EQ(i1.metadata_value("format"), "cgats");
  EXPECT_EQ(i1.distributions.channel_count(), 6u);
  const SpectralTable sp = read_spectral_file((kTestData / "cgats" / "argyll_d50.sp").string());
  EXPECT_EQ(sp.metadata_value("format"), "cgats");
  EXPECT_EQ(sp.distributions.size(), 107u);
}

TEST(SpectralFile, UnreadablePathsCannotBeOpened) {
  for (const std::filesystem::path& path : {kTestData / "no_such_file.sp", kTestData / "no_such_dir" / "x.csv", kTestData / "csv"}) {
    try {
      read_spectral_file(path.string());
      ADD_FAILURE() << path << ": no exception";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), path.string());
      EXPECT_EQ(e.line(), 0u);
      EXPECT_EQ(e.message(), "cannot open file for reading");
    }
  }
}

// Each file of tests/data/malformed/ (CSV after colour-science, CGATS after ArgyllCMS .ti3/.sp
// and i1Profiler exports) is listed in expected_messages.txt with the line and a substring of
// the message its ParseError must carry. Adding a case is adding a file and a line.
TEST(SpectralFile, MalformedFilesThrowTheirExpectedMessage) {
  const std::filesystem::path dir = kTestData / "malformed";
  test_support::expect_every_malformed_input_rejected(
      dir, [](const std::string& path) { return std::to_string(read_spectral_file(path).distributions.channel_count()) + " channels"; }, 40u);
}

}  // namespace
}  // namespace specshade
