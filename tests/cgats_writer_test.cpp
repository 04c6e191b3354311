// CGATS.17 writer (spectral/io/cgats_writer.hpp): the text it writes, read back by the
// project's CGATS reader and by ArgyllCMS's spec2cie, on BabelColor's ColorChecker averages
// from data/.
#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "colorchecker.hpp"
#include "file_contents.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/io/cgats_reader.hpp"
#include "spectral/io/cgats_writer.hpp"
#include "spectral/sample_colours.hpp"
#include "spectral/sample_sets.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::file_contents;
using test_support::colorchecker;
// XYZ of the samples (perfect diffuser Y = 100) under D50, CIE 1931 2°, as computed fields.
std::vector<CgatsComputedField> xyz_fields(const MultiSpectralDistributions& samples) {
  ColourSettings settings;
  const ColourCalculator calculator(illuminant("D50"), settings);
  std::vector<CgatsComputedField> fields{{"XYZ_X", {}}, {"XYZ_Y", {}}, {"XYZ_Z", {}}};
  for (const SampleColour& c : calculator.colours(samples))
    for (int k = 0; k < 3; ++k) fields[static_cast<std::size_t>(k)].values.push_back(c.XYZ[k]);
  return fields;
}

// One CGATS table read generically: field names and the rows' tokens (quotes removed, ""
// inside a string standing for one quote), enough to read what spec2cie writes.
struct PlainTable {
  std::vector<std::string> fields;
  std::vector<std::vector<std::string>> rows;
  std::size_t column(const std::string& name) const {
    const auto it = std::find(fields.begin(), fields.end(), name);
    EXPECT_NE(it, fields.end()) << name;
    return static_cast<std::size_t>(it - fields.begin());
  }
};

std::vector<std::string> tokens(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < line.size()) {
    if (std::isspace(static_cast<unsigned char>(line[i]))) {
      ++i;
      continue;
    }
    std::string token;
    if (line[i] == '"') {
      for (++i; i < line.size(); ++i) {
        if (line[i] == '"' && i + 1 < line.size() && line[i + 1] == '"') token += line[i++];
        else if (line[i] == '"') break;
        else token += line[i];
      }
      ++i;
    } else {
      while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) token += line[i++];
    }
    out.push_back(token);
  }
  return out;
}

PlainTable plain_table(const std::string& text) {
  PlainTable t;
  std::istringstream in(text);
  std::string line;
  enum { Header, Format, Data } state = Header;
  while (std::getline(in, line)) {
    const auto words = tokens(line);
    if (words.empty()) continue;
    if (words[0] == "BEGIN_DATA_FORMAT") state = Format;
    else if (words[0] == "END_DATA_FORMAT") state = Header;
    else if (words[0] == "BEGIN_DATA") state = Data;
    else if (words[0] == "END_DATA") state = Header;
    else if (state == Format) t.fields.insert(t.fields.end(), words.begin(), words.end());
    else if (state == Data) t.rows.push_back(words);
  }
  return t;
}

TEST(CgatsWriter, WritesArgyllsLayout) {
  // Three samples at 400, 410, 420 nm; a quote in a name.
  Eigen::MatrixXd values(3, 2);
  values << 0.5, 0.125, 0.25, 0.1, 1.0, 0.3;
  const MultiSpectralDistributions samples({400, 410, 420}, values, {"grey", "say \"cheese\""}, "Two patches");
  SpectralCgatsOptions options;
  options.created = "Sat Mar 02 14:21:07 2024";
  options.keywords = {{"DEVICE_CLASS", "OUTPUT"}};
  options.computed_fields = {{"LAB_L", {76.0693, 37.5}}};
  EXPECT_EQ(cgats_text(spectral_cgats_table(samples, options)),
            "CTI3\n"
            "\n"
            "DESCRIPTOR \"Two patches\"\n"
            "ORIGINATOR \"specshade\"\n"
            "CREATED \"Sat Mar 02 14:21:07 2024\"\n"
            "KEYWORD \"DEVICE_CLASS\"\n"
            "DEVICE_CLASS \"OUTPUT\"\n"
            "KEYWORD \"SPECTRAL_BANDS\"\n"
            "SPECTRAL_BANDS \"3\"\n"
            "KEYWORD \"SPECTRAL_START_NM\"\n"
            "SPECTRAL_START_NM \"400.000000\"\n"
            "KEYWORD \"SPECTRAL_END_NM\"\n"
            "SPECTRAL_END_NM \"420.000000\"\n"
            "KEYWORD \"SPECTRAL_NORM\"\n"
            "SPECTRAL_NORM \"100.000000\"\n"
            "\n"
            "KEYWORD \"SPEC_400\"\n"
            "KEYWORD \"SPEC_410\"\n"
            "KEYWORD \"SPEC_420\"\n"
            "NUMBER_OF_FIELDS 6\n"
            "BEGIN_DATA_FORMAT\n"
            "SAMPLE_ID SAMPLE_NAME SPEC_400 SPEC_410 SPEC_420 LAB_L\n"
            "END_DATA_FORMAT\n"
            "\n"
            "NUMBER_OF_SETS 2\n"
            "BEGIN_DATA\n"
            "1 \"grey\" 50 25 100 76.0693\n"
            "2 \"say \"\"cheese\"\"\" 12.5 10 30 37.5\n"
            "END_DATA\n");
}

TEST(CgatsWriter, ColorCheckerReadsBackThroughTheCgatsReader) {
  const MultiSpectralDistributions& reference = colorchecker();
  SpectralCgatsOptions options;
  options.computed_fields = xyz_fields(reference);
  test_support::TemporaryDirectory dir;
  const std::string path = dir.file("colorchecker.ti3");
  write_cgats_file(path, spectral_cgats_table(reference, options));

  const SpectralTable t = read_cgats_file(path);
  EXPECT_EQ(t.distributions.wavelengths_nm(), reference.wavelengths_nm());
  EXPECT_EQ(t.distributions.labels(), reference.labels());  // SAMPLE_NAME
  // Written as value x 100 in the shortest exact text, divided by SPECTRAL_NORM on reading:
  // equal to the last bit or two.
  EXPECT_TRUE(t.distributions.values().isApprox(reference.values(), 1e-15));
  EXPECT_EQ(t.distributions.name(), reference.name());  // DESCRIPTOR
  EXPECT_EQ(t.metadata_value("identifier"), "CTI3");
  EXPECT_EQ(t.metadata_value("SPECTRAL_NORM"), "100.000000");
  EXPECT_EQ(t.metadata_value("ORIGINATOR"), "specshade");
  EXPECT_TRUE(t.warnings.empty());

  // The computed fields are there, exactly.
  const PlainTable plain = plain_table(file_contents(path));
  ASSERT_EQ(plain.rows.size(), 24u);
  const std::size_t x = plain.column("XYZ_X");
  EXPECT_EQ(x, 2 + reference.size());  // after SAMPLE_ID, SAMPLE_NAME and the 36 bands
  for (std::size_t i = 0; i < 24; ++i)
    EXPECT_EQ(std::stod(plain.rows[i][x + 1]), options.computed_fields[1].values[i]) << i;
}

TEST(CgatsWriter, ThirdNanometreBandsKeepTheirExactGrid) {
  // Argyll spotread -H: 3.33 nm bands named SPEC_383, SPEC_387, ...; the keywords carry the grid.
  const SpectralShape shape{380.0, 730.0, 10.0 / 3.0};
  const MultiSpectralDistributions hires = colorchecker().aligned(shape);
  const CgatsTable table = spectral_cgats_table(hires);
  ASSERT_EQ(table.field_names.size(), 2 + 106u);
  EXPECT_EQ(table.field_names[3], "SPEC_383");
  EXPECT_EQ(table.field_names[4], "SPEC_387");
  const SpectralTable back = read_cgats_text(cgats_text(table), "hires.sp");
  ASSERT_EQ(back.distributions.size(), 106u);
  EXPECT_NEAR(back.distributions.wavelengths_nm()[1], 380.0 + 10.0 / 3.0, 1e-12);
  EXPECT_TRUE(back.distributions.values().isApprox(hires.values(), 1e-15));
}

TEST(CgatsWriter, GenericTableKeepsStringsAndNumbersExactly) {
  CgatsTable table;
  table.identifier = "CGATS.17";
  table.keywords = {{"ORIGINATOR", "a \"quoted\" tool"}, {"MEASUREMENT_SOURCE", "Illumination=D50\tObserverAngle=2"}};
  table.field_names = {"SAMPLE_ID", "SAMPLE_NAME", "SPECTRAL_NM400", "SPECTRAL_NM500"};
  table.rows = {{1.0, std::string("A1"), 0.1 + 0.2, 1e-300}, {2.0, std::string(""), 5e-324, 1.5}};
  const SpectralTable t = read_cgats_text(cgats_text(table), "generic.txt");
  EXPECT_EQ(t.metadata_value("ORIGINATOR"), "a \"quoted\" tool");
  EXPECT_EQ(t.metadata_value("MEASUREMENT_SOURCE"), "Illumination=D50\tObserverAngle=2");
  EXPECT_EQ(t.distributions.labels(), (std::vector<std::string>{"A1", "2"}));  // empty name: SAMPLE_ID
  EXPECT_EQ(t.distributions.values()(0, 0), 0.1 + 0.2);  // 0.30000000000000004
  EXPECT_EQ(t.distributions.values()(1, 0), 1e-300);
  EXPECT_EQ(t.distributions.values()(0, 1), 5e-324);   // subnormal
  EXPECT_EQ(t.distributions.values()(1, 1), 1.5);
  EXPECT_FALSE(t.metadata_value("scale").has_value());  // no value above 2: not percent
}

TEST(CgatsWriter, RefusesWhatCgatsCannotHold) {
  const auto message = [](const CgatsTable& table) -> std::string {
    try {
      (void)cgats_text(table);
    } catch (const InvalidArgument& e) {
      return e.what();
    }
    return "no error";
  };
  CgatsTable ok;
  ok.field_names = {"SAMPLE_ID", "XYZ_Y"};
  ok.rows = {{1.0, 50.0}};
  EXPECT_EQ(cgats_text(ok).substr(0, 10), "CGATS.17\n\n");

  CgatsTable t = ok;
  t.rows[0].pop_back();
  EXPECT_NE(message(t).find("set 1 has 1 values; expected 2, one per field"), std::string::npos) << message(t);
  t = ok;
  t.rows[0][1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(message(t).find("set 1, field XYZ_Y is nan; expected a finite number"), std::string::npos) << message(t);
  t = ok;
  t.rows[0][1] = std::string("two\nlines");
  EXPECT_NE(message(t).find("contains a line break"), std::string::npos) << message(t);
  t = ok;
  t.keywords = {{"BAD NAME", "x"}};
  EXPECT_NE(message(t).find("keyword 'BAD NAME'"), std::string::npos) << message(t);
  t = ok;
  t.keywords = {{"END_DATA", "x"}};
  EXPECT_NE(message(t).find("not a CGATS structure word"), std::string::npos) << message(t);
  t = ok;
  t.field_names = {"XYZ_Y", "XYZ_Y"};
  EXPECT_NE(message(t).find("field 'XYZ_Y' given twice"), std::string::npos) << message(t);
  t = ok;
  t.identifier = "two words";
  EXPECT_NE(message(t).find("identifier 'two words'"), std::string::npos) << message(t);

  // Spectral tables: uniform grids of >= 1 nm only, a computed value per sample.
  const MultiSpectralDistributions irregular({400, 410, 430}, Eigen::MatrixXd::Ones(3, 1), {"a"});
  EXPECT_THROW(spectral_cgats_table(irregular), InvalidArgument);
  const MultiSpectralDistributions fine({400, 400.5, 401}, Eigen::MatrixXd::Ones(3, 1), {"a"});
  try {
    spectral_cgats_table(fine);
    ADD_FAILURE() << "0.5 nm bands accepted";
  } catch (const InvalidArgument& e) {
    EXPECT_NE(std::string(e.what()).find("wavelengths 400.5 and 401 nm both round to field SPEC_401"), std::string::npos) << e.what();
  }
  SpectralCgatsOptions options;
  options.computed_fields = {{"XYZ_Y", {1.0, 2.0}}};
  EXPECT_THROW(spectral_cgats_table(colorchecker(), options), InvalidArgument);
  options = {};
  options.spectral_norm = 0;
  EXPECT_THROW(spectral_cgats_table(colorchecker(), options), InvalidArgument);

  test_support::TemporaryDirectory dir;
  EXPECT_THROW(write_cgats_file(dir.file("missing/dir/x.ti3"), ok), Error);
  EXPECT_THROW(write_cgats_file(dir.file("bad.ti3"), t), Error);
  EXPECT_FALSE(std::filesystem::exists(dir.file("bad.ti3")));  // an invalid table creates no file
}

std::string find_program(const std::string& name) {
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/bin:/bin";
  for (std::size_t begin = 0; begin <= dirs.size();) {
    const std::size_t end = std::min(dirs.find(':', begin), dirs.size());
    const std::filesystem::path candidate = std::filesystem::path(dirs.substr(begin, end - begin)) / name;
    if (!dirs.substr(begin, end - begin).empty() && ::access(candidate.c_str(), X_OK) == 0) return candidate.string();
    begin = end + 1;
  }
  return {};
}

TEST(CgatsWriter, ArgyllSpec2cieReadsItAndAgreesOnXyz) {
  // ArgyllCMS spec2cie recomputes XYZ_X XYZ_Y XYZ_Z (D50, CIE 1931 2°, Y = 100 for the
  // perfect diffuser: its defaults) from the spectral fields of a .ti3 and appends L*a*b*.
  const std::string spec2cie = find_program("spec2cie");
  if (spec2cie.empty()) GTEST_SKIP() << "ArgyllCMS spec2cie not installed (Debian package argyll)";

  const MultiSpectralDistributions& reference = colorchecker();
  SpectralCgatsOptions options;
  options.keywords = {{"DEVICE_CLASS", "OUTPUT"}};  // spec2cie requires it in a .ti3
  options.computed_fields = xyz_fields(reference);
  test_support::TemporaryDirectory dir;
  const std::string in = dir.file("ours.ti3"), out = dir.file("argyll.ti3");
  write_cgats_file(in, spectral_cgats_table(reference, options));
  const std::string command = "'" + spec2cie + "' '" + in + "' '" + out + "' > '" + dir.file("log") + "' 2>&1";
  ASSERT_EQ(std::system(command.c_str()), 0) << file_contents(dir.file("log"));

  const PlainTable argyll = plain_table(file_contents(out));
  ASSERT_EQ(argyll.rows.size(), 24u);
  const std::size_t name = argyll.column("SAMPLE_NAME"), x = argyll.column("XYZ_X");
  EXPECT_NE(std::find(argyll.fields.begin(), argyll.fields.end(), "LAB_L"), argyll.fields.end());
  double largest_difference = 0;
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(argyll.rows[i][name], reference.labels()[i]);
    for (std::size_t k = 0; k < 3; ++k) {
      const double theirs = std::stod(argyll.rows[i][x + k]);
      const double ours = options.computed_fields[k].values[i];
      // Argyll integrates on its own tables, specshade with the ASTM E308 weights on 5 nm: the
      // largest difference over the 24 patches was 0.0077 (Argyll 2.3.1, Debian 12).
      EXPECT_NEAR(theirs, ours, 0.02) << reference.labels()[i] << " " << "XYZ"[k];
      largest_difference = std::max(largest_difference, std::abs(theirs - ours));
    }
  }
  RecordProperty("largest_xyz_difference", std::to_string(largest_difference));

  // What Argyll wrote reads back through the CGATS reader: the same spectra (percent, no
  // SPECTRAL_NORM in its output).
  const SpectralTable back = read_cgats_file(out);
  EXPECT_EQ(back.distributions.labels(), reference.labels());
  EXPECT_TRUE(back.distributions.values().isApprox(reference.values(), 1e-5));
}

}  // namespace
}  // namespace specshade
