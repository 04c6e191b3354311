// Spectral CSV files as instruments and spreadsheets export them (spectral/io/csv_reader.hpp):
// the 24 BabelColor ColorChecker spectra written by the test in each layout and dialect,
// read back, and their XYZ checked against colour-science 0.4.6's (tests/reference/
// colorchecker_D65_2deg_astm_e308_10nm.csv: D65, CIE 1931 2°, ASTM E308 at 10 nm).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

#include "colorchecker.hpp"
#include "reference_tables.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/io/csv_reader.hpp"
#include "spectral/io/delimited_text.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {
namespace {

using test_support::colorchecker;
// Shortest round-trip form, with ',' as the decimal mark when asked.
std::string number(double value, bool decimal_comma = false) {
  std::string text = fmt::format("{}", value);
  if (decimal_comma) std::replace(text.begin(), text.end(), '.', ',');
  return text;
}

struct Dialect {
  char separator = ',';
  bool decimal_comma = false;
  std::function<std::string(const std::string&)> name = [](const std::string& n) { return n; };
};

std::string samples_as_columns(const Dialect& d, const std::string& first_cell = "wavelength_nm") {
  const auto& cc = colorchecker();
  std::string text = first_cell;
  for (const auto& label : cc.labels()) text += d.separator + d.name(label);
  text += "\n";
  for (std::size_t i = 0; i < cc.size(); ++i) {
    text += number(cc.wavelengths_nm()[i]);
    for (Eigen::Index c = 0; c < cc.values().cols(); ++c)
      text += d.separator + number(cc.values()(static_cast<Eigen::Index>(i), c), d.decimal_comma);
    text += "\r\n";
  }
  return text;
}

// header_cell(nm) writes a wavelength of the header (380, 380nm, SPEC_380, ...).
std::string samples_as_rows(const Dialect& d, const std::function<std::string(double)>& header_cell,
                            const std::string& leading = "name", const std::string& trailing_header = "",
                            const std::string& trailing_values = "") {
  const auto& cc = colorchecker();
  std::string text = leading;
  for (const double nm : cc.wavelengths_nm()) text += d.separator + header_cell(nm);
  text += trailing_header + "\n";
  for (Eigen::Index c = 0; c < cc.values().cols(); ++c) {
    std::string row = d.name(cc.labels()[static_cast<std::size_t>(c)]);
    if (leading.find(d.separator) != std::string::npos) row = std::to_string(c + 1) + d.separator + row;
    text += row;
    for (Eigen::Index i = 0; i < cc.values().rows(); ++i) text += d.separator + number(cc.values()(i, c), d.decimal_comma);
    text += trailing_values + "\n";
  }
  return text;
}

// XYZ of the table's spectra against colour-science's, with the labels the test expects.
void expect_colorchecker_XYZ(const SpectralTable& table, const std::vector<std::string>& labels) {
  const auto& d = table.distributions;
  ASSERT_EQ(d.channel_count(), 24u) << table.source;
  EXPECT_EQ(d.labels(), labels) << table.source;
  EXPECT_EQ(d.wavelengths_nm(), colorchecker().wavelengths_nm()) << table.source;
  const auto reference = test_support::read_reference("colorchecker_D65_2deg_astm_e308_10nm.csv");
  ASSERT_EQ(reference.size(), 24u);
  const auto d65 = illuminant("D65");
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &d65, TristimulusMethod::ASTME308, {380, 780, 10});
  const Eigen::Matrix3Xd XYZ = msds_to_XYZ(d, weights);
  for (std::size_t i = 0; i < 24; ++i)
    for (int j = 0; j < 3; ++j)
      EXPECT_NEAR(XYZ(j, static_cast<Eigen::Index>(i)), reference[i].values[static_cast<std::size_t>(j)], 1e-6)
          << table.source << " " << reference[i].name;
}

std::vector<std::string> labels(const std::function<std::string(const std::string&)>& f = {}) {
  std::vector<std::string> out = colorchecker().labels();
  if (f) std::transform(out.begin(), out.end(), out.begin(), f);
  return out;
}

TEST(CsvLayouts, SamplesAsColumns) {
  expect_colorchecker_XYZ(read_spectral_csv_text(samples_as_columns({}), "columns.csv"), labels());
}

TEST(CsvLayouts, SamplesAsRowsWithEveryHeaderSpelling) {
  const std::vector<std::function<std::string(double)>> spellings{
      [](double nm) { return number(nm); },
      [](double nm) { return number(nm) + "nm"; },
      [](double nm) { return number(nm) + " nm"; },
      [](double nm) { return "nm" + number(nm); },
      [](double nm) { return "R" + number(nm); },
      [](double nm) { return "SPEC_" + number(nm); },
      [](double nm) { return "spectral_" + number(nm); },
  };
  for (const auto& spelling : spellings) {
    const std::string text = samples_as_rows({}, spelling);
    SCOPED_TRACE(text.substr(0, 40));
    expect_colorchecker_XYZ(read_spectral_csv_text(text, "rows.csv"), labels());
  }
}

TEST(CsvLayouts, SamplesAsRowsNameColumnAndTrailingColumns) {
  // An i1Profiler-like export: an id column, the names, the spectrum, then L*a*b*.
  const std::string text = samples_as_rows({}, [](double nm) { return number(nm) + "nm"; }, "SampleID,SAMPLE_NAME",
                                           ",LAB_L,LAB_A,LAB_B", ",50,0,0");
  const SpectralTable table = read_spectral_csv_text(text, "i1.csv");
  expect_colorchecker_XYZ(table, labels());  // named by SAMPLE_NAME, not by SampleID
  ASSERT_EQ(table.notes.size(), 1u);
  EXPECT_EQ(table.notes[0], "i1.csv:1: columns after the wavelengths ignored: LAB_L, LAB_A, LAB_B");
}

TEST(CsvLayouts, SemicolonsWithDecimalCommas) {
  const Dialect european{';', true};
  expect_colorchecker_XYZ(read_spectral_csv_text(samples_as_columns(european), "eu_columns.csv"), labels());
  expect_colorchecker_XYZ(
      read_spectral_csv_text(samples_as_rows(european, [](double nm) { return number(nm); }), "eu_rows.csv"), labels());
  const Dialect tabs{'\t', true};
  expect_colorchecker_XYZ(read_spectral_csv_text(samples_as_columns(tabs), "eu.tsv"), labels());
  // With ',' as the separator, "0,5" is two cells, never a number.
  EXPECT_THROW(read_spectral_csv_text("wavelength_nm,a\n400,\"0,5\"\n", "x.csv"), ParseError);
}

TEST(CsvLayouts, QuotedNamesAsRfc4180) {
  // Names holding the separator, quotes and a line break.
  const auto quoted = [](const std::string& name) { return name + ", \"matte\""; };
  Dialect d;
  d.name = [&](const std::string& name) {
    std::string escaped;
    for (char c : quoted(name)) escaped += c == '"' ? std::string("\"\"") : std::string(1, c);
    return "\"" + escaped + "\"";
  };
  expect_colorchecker_XYZ(read_spectral_csv_text(samples_as_columns(d), "q_columns.csv"), labels(quoted));
  expect_colorchecker_XYZ(read_spectral_csv_text(samples_as_rows(d, [](double nm) { return number(nm); }), "q_rows.csv"),
                          labels(quoted));
  const SpectralTable multiline = read_spectral_csv_text("wavelength_nm,\"two\nlines\"\n400,0.1\n410,0.2\n", "m.csv");
  EXPECT_EQ(multiline.distributions.labels(), std::vector<std::string>{"two\nlines"});
}

TEST(CsvLayouts, MetadataLinesAboveTheHeader) {
  const std::string text = "Instrument,CS-2000\nOperator,\"Smith, J.\"\n\n" + samples_as_columns({});
  const SpectralTable table = read_spectral_csv_text(text, "cs2000.csv");
  expect_colorchecker_XYZ(table, labels());
  EXPECT_EQ(table.metadata_value("Instrument"), "CS-2000");
  EXPECT_EQ(table.metadata_value("Operator"), "Smith, J.");
  ASSERT_EQ(table.notes.size(), 1u);
  EXPECT_NE(table.notes[0].find("cs2000.csv:1: skipped 2 lines above the header on line 4"), std::string::npos)
      << table.notes[0];
  EXPECT_NE(table.notes[0].find("prefix metadata lines with '#'"), std::string::npos);
  // The same above a header of wavelengths.
  const SpectralTable rows =
      read_spectral_csv_text("Instrument,CS-2000\n" + samples_as_rows({}, [](double nm) { return number(nm); }), "r.csv");
  expect_colorchecker_XYZ(rows, labels());
  EXPECT_EQ(rows.notes.size(), 1u);
}

TEST(CsvLayouts, LayoutForcedOrKeptApart) {
  // Sample names that end in numbers are not wavelengths: TCS01 ... and R01 ... (a prefix of
  // wavelengths, but below 100 nm) head columns.
  const SpectralTable tcs = read_spectral_csv_text("x,TCS01,TCS02,TCS03\n400,0.1,0.2,0.3\n410,0.1,0.2,0.3\n", "t.csv");
  EXPECT_EQ(tcs.distributions.labels(), (std::vector<std::string>{"TCS01", "TCS02", "TCS03"}));
  const SpectralTable r = read_spectral_csv_text("x,R01,R02,R03\n400,0.1,0.2,0.3\n410,0.1,0.2,0.3\n", "t.csv");
  EXPECT_EQ(r.distributions.labels(), (std::vector<std::string>{"R01", "R02", "R03"}));
  // A headerless row (wavelength, then values) is not a header of wavelengths.
  const SpectralTable headerless = read_spectral_csv_text("400,0.1,0.2,0.3\n410,0.2,0.3,0.4\n", "h.csv");
  EXPECT_EQ(headerless.distributions.labels(), (std::vector<std::string>{"1", "2", "3"}));
  // A first cell naming the wavelength column keeps samples as columns, whatever follows.
  const SpectralTable named = read_spectral_csv_text("wavelength,400,410,420\n500,1,2,3\n510,1,2,3\n", "n.csv");
  EXPECT_EQ(named.distributions.labels(), (std::vector<std::string>{"400", "410", "420"}));
  // Forcing rows on a columns file says what it expected.
  try {
    read_spectral_csv_text(samples_as_columns({}), "c.csv", SpectralCsvLayout::SamplesAsRows);
    ADD_FAILURE() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1u);
    EXPECT_NE(e.message().find("expected a header of wavelengths for samples as rows"), std::string::npos) << e.what();
  }
  // Forcing columns on a rows file finds no row of numbers, and says what it expected.
  try {
    read_spectral_csv_text(samples_as_rows({}, [](double nm) { return number(nm); }), "r.csv",
                           SpectralCsvLayout::SamplesAsColumns);
    ADD_FAILURE() << "read";
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line(), 1u);
    EXPECT_NE(e.message().find("no line starts with a number"), std::string::npos) << e.what();
  }
  EXPECT_EQ(parse_spectral_csv_layout("rows"), SpectralCsvLayout::SamplesAsRows);
  EXPECT_THROW(parse_spectral_csv_layout("diagonal"), InvalidArgument);
}

TEST(CsvLayouts, MalformedRowsAndQuotes) {
  const auto expect_error = [](const std::string& text, std::size_t line, const std::string& message) {
    try {
      read_spectral_csv_text(text, "bad.csv");
      ADD_FAILURE() << "read: " << text;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), line) << e.what();
      EXPECT_NE(e.message().find(message), std::string::npos) << e.what();
    }
  };
  expect_error("name,400,410,420\na,0.1,0.2\n", 2, "expected 4 columns (as in the header on line 1), found 3");
  expect_error("name,400,410,420\na,0.1,x,0.3\n", 2, "sample 'a' at 410: expected a number, found 'x'");
  expect_error("name,400,410,420\na,0.1,nan,0.3\n", 2, "sample 'a' at 410: 'nan' is not a finite number");
  expect_error("name,400,410,420\n", 1, "header but no data rows");
  expect_error("wavelength_nm,a\n400,0.1\n410,\"0.2\n", 3, "a quoted field opened on this line is not closed");
  expect_error("wavelength_nm,\"a\"b\n400,0.1\n", 1, "text after the closing quote of a field");
  expect_error("name,0.38,0.39,0.40\na,0.1,0.2,0.3\n", 1, "look like micrometres or metres");
}

TEST(DelimitedText, DetectsTheSeparator) {
  EXPECT_EQ(detect_separator("a,b\n1,2\n"), ',');
  EXPECT_EQ(detect_separator("a;b\n1;0,5\n2;0,6\n"), ';');  // more commas than semicolons
  EXPECT_EQ(detect_separator("a\tb\n1\t0,5\n"), '\t');
  EXPECT_EQ(detect_separator("# a;b;c\n\"x;y\",b\n1,2\n"), ',');  // comments and quotes do not count
  EXPECT_EQ(detect_separator(""), ',');
}

// One rule for the decimal mark of a number, on both paths of the reader: ',' in a field that
// holds one where the separator is ';' or tab, '.' everywhere else.
TEST(DelimitedText, OneDecimalMarkRuleForFieldsAndRowsReadInPlace) {
  const DelimitedTextReader semicolons("", ';'), tabs("", '\t'), commas("", ','),
      blanks("", DelimitedTextReader::kBlankSeparated);
  EXPECT_EQ(semicolons.decimal_mark("0,5"), ',');
  EXPECT_EQ(tabs.decimal_mark("0,5"), ',');
  EXPECT_EQ(semicolons.decimal_mark("0.5"), '.');
  EXPECT_EQ(commas.decimal_mark("0,5"), '.');
  EXPECT_EQ(blanks.decimal_mark("0,5"), '.');
  EXPECT_EQ(semicolons.number("0,25").value, 0.25);
  EXPECT_EQ(semicolons.number("1e3").value, 1000.0);
  EXPECT_EQ(semicolons.number("1,5e999").problem, NumberProblem::OutOfRange);
  EXPECT_EQ(semicolons.number(".5e999").problem, NumberProblem::OutOfRange);
  EXPECT_EQ(semicolons.number("1,5.2").problem, NumberProblem::NotANumber);
  EXPECT_EQ(blanks.number("0,5").problem, NumberProblem::NotANumber);

  // Rows read in place: marks mixed from field to field, each number in its own.
  DelimitedTextReader reader("0,5;1.5;2;,25\n1.5;0,5;3,;4\n1,5.2;1\n", ';');
  const std::vector<FieldKind> four(4, FieldKind::Number), two(2, FieldKind::Number);
  std::vector<double> values;
  ASSERT_TRUE(reader.next_number_record(four, values));
  ASSERT_TRUE(reader.next_number_record(four, values));
  EXPECT_EQ(values, (std::vector<double>{0.5, 1.5, 2, 0.25, 1.5, 0.5, 3, 4}));
  const auto mark = reader.mark();
  EXPECT_FALSE(reader.next_number_record(two, values));  // "1,5.2" is a number in neither mark
  EXPECT_EQ(values.size(), 8u);
  EXPECT_EQ(reader.mark().position, mark.position);
}

// Blank-separated text (CGATS data): fields between runs of blanks, quoted strings on one
// line, '#' comments; what the fast path refuses is left unread for the caller.
TEST(DelimitedText, BlankSeparatedRowsReadInPlace) {
  const std::string text =
      "s1 0.25\t 0.5\n"
      "  \"A 2\" +.75 1e-3   # a comment\r\n"
      "\"\" 1 2\v\n"
      "\"A\"0.5 1\n"    // no blank after the quote
      "s5 0.5#x 1\n"      // '#' inside a field
      "\"a\"\"b\" 1 2\n"  // a doubled quote
      "s7 0,5 1\n"        // a comma is no decimal mark here
      "s8 1\n"            // too few fields
      "# only a comment\n"
      "\n"
      "s9 3 4";
  DelimitedTextReader reader(text, DelimitedTextReader::kBlankSeparated);
  const std::vector<FieldKind> kinds{FieldKind::Text, FieldKind::Number, FieldKind::Number};
  std::vector<double> values;
  std::vector<std::string_view> texts;
  ASSERT_TRUE(reader.next_number_record(kinds, values, &texts));
  EXPECT_EQ(texts, (std::vector<std::string_view>{"s1"}));
  EXPECT_EQ(reader.record_line(), 1u);
  ASSERT_TRUE(reader.next_number_record(kinds, values, &texts));
  EXPECT_EQ(texts, (std::vector<std::string_view>{"\"A 2\""}));  // with its quotes
  EXPECT_EQ(reader.record_line(), 2u);
  ASSERT_TRUE(reader.next_number_record(kinds, values, &texts));
  EXPECT_EQ(texts, (std::vector<std::string_view>{"\"\""}));
  EXPECT_EQ(values, (std::vector<double>{0.25, 0.5, 0.75, 1e-3, 1, 2}));
  std::string_view line;
  for (const std::size_t refused : {4u, 5u, 6u, 7u, 8u, 9u, 10u}) {
    EXPECT_FALSE(reader.next_number_record(kinds, values, &texts)) << refused;
    EXPECT_TRUE(texts.empty());
    ASSERT_TRUE(reader.next_line(line));
    EXPECT_EQ(reader.record_line(), refused);
  }
  EXPECT_EQ(line, "");
  EXPECT_EQ(values.size(), 6u);
  ASSERT_TRUE(reader.next_number_record(kinds, values, &texts));  // the last line, without a line break
  EXPECT_EQ(reader.record_line(), 11u);
  EXPECT_TRUE(reader.at_end());
  EXPECT_FALSE(reader.next_line(line));
}

}  // namespace
}  // namespace specshade
