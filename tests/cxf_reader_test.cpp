// CxF3 (ISO 17972-1) reflectance files. The documents are written here the way X-Rite
// i1Profiler exports a chart measurement (cc:FileInformation, cc:Object ObjectType="Target",
// cc:ReflectanceSpectrum with StartWL, one M0/M1/M2 cc:ColorSpecification each with its
// cc:MeasurementSpec and cc:WavelengthRange), holding BabelColor's ColorChecker averages from
// data/, so the values read are checked against that dataset and its colours.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <string>
#include <vector>

#include "colorchecker.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/io/cxf_reader.hpp"
#include "spectral/io/spectral_file.hpp"
#include "spectral/sample_colours.hpp"
#include "spectral/sample_sets.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::colorchecker;
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '&') out += "&amp;";
    else if (c == '<') out += "&lt;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// A CxF3 document of samples as i1Profiler writes one: every object with one M0 spectrum.
std::string i1profiler_cxf(const MultiSpectralDistributions& samples, double start_nm, double increment_nm) {
  std::string objects;
  for (std::size_t c = 0; c < samples.channel_count(); ++c) {
    std::string values;
    for (Eigen::Index r = 0; r < samples.values().rows(); ++r)
      values += fmt::format("{}{}", r ? " " : "", samples.values()(r, static_cast<Eigen::Index>(c)));
    objects += fmt::format(
        "      <cc:Object ObjectType=\"Target\" Name=\"{}\" Id=\"{}\">\n"
        "        <cc:CreationDate>2024-03-02T14:21:07+01:00</cc:CreationDate>\n"
        "        <cc:ColorValues>\n"
        "          <cc:ReflectanceSpectrum ColorSpecification=\"CSB5E54A7D\" StartWL=\"{}\">{}</cc:ReflectanceSpectrum>\n"
        "        </cc:ColorValues>\n"
        "      </cc:Object>\n",
        xml_escaped(samples.labels()[c]), c + 1, start_nm, values);
  }
  return fmt::format(
      "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      "<cc:CxF xmlns:cc=\"http://colorexchangeformat.com/CxF3-core\" "
      "xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
      "xsi:schemaLocation=\"http://colorexchangeformat.com/CxF3-core http://colorexchangeformat.com/CxF3-core.xsd\">\n"
      "  <cc:FileInformation>\n"
      "    <cc:Creator>i1Profiler 3.8.1.19214</cc:Creator>\n"
      "    <cc:CreationDate>2024-03-02T14:21:07+01:00</cc:CreationDate>\n"
      "    <cc:Description>ColorChecker Classic</cc:Description>\n"
      "  </cc:FileInformation>\n"
      "  <cc:Resources>\n"
      "    <cc:ObjectCollection>\n"
      "{}"
      "    </cc:ObjectCollection>\n"
      "    <cc:ColorSpecificationCollection>\n"
      "      <cc:ColorSpecification Id=\"CSB5E54A7D\">\n"
      "        <cc:TristimulusSpec>\n"
      "          <cc:Illuminant>D50</cc:Illuminant>\n"
      "          <cc:Observer>2_Degree</cc:Observer>\n"
      "          <cc:Method>E308</cc:Method>\n"
      "        </cc:TristimulusSpec>\n"
      "        <cc:MeasurementSpec>\n"
      "          <cc:MeasurementType>Spectrum_Reflectance</cc:MeasurementType>\n"
      "          <cc:GeometryChoice>\n"
      "            <cc:SingleAngle>\n"
      "              <cc:IlluminationAngle>45</cc:IlluminationAngle>\n"
      "              <cc:MeasurementAngle>0</cc:MeasurementAngle>\n"
      "            </cc:SingleAngle>\n"
      "          </cc:GeometryChoice>\n"
      "          <cc:WavelengthRange StartWL=\"{}\" Increment=\"{}\"/>\n"
      "          <cc:CalibrationStandard>XRGA</cc:CalibrationStandard>\n"
      "          <cc:Device>\n"
      "            <cc:Model>i1Pro 2</cc:Model>\n"
      "            <cc:SerialNumber>1234567</cc:SerialNumber>\n"
      "          </cc:Device>\n"
      "        </cc:MeasurementSpec>\n"
      "      </cc:ColorSpecification>\n"
      "    </cc:ColorSpecificationCollection>\n"
      "  </cc:Resources>\n"
      "</cc:CxF>\n",
      objects, start_nm, increment_nm);
}

// A document with the objects given and one specification, CS1: 400 nm in 10 nm steps.
std::string small_cxf(const std::string& objects, const std::string& wavelength_range = "StartWL=\"400\" Increment=\"10\"") {
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"                                    // line 1
         "<cc:CxF xmlns:cc=\"http://colorexchangeformat.com/CxF3-core\">\n"                // 2
         "  <cc:Resources>\n"                                                               // 3
         "    <cc:ObjectCollection>\n" +                                                    // 4
         objects +                                                                          // 5...
         "    </cc:ObjectCollection>\n"
         "    <cc:ColorSpecificationCollection>\n"
         "      <cc:ColorSpecification Id=\"CS1\">\n"
         "        <cc:MeasurementSpec><cc:WavelengthRange " +
         wavelength_range +
         "/></cc:MeasurementSpec>\n"
         "      </cc:ColorSpecification>\n"
         "    </cc:ColorSpecificationCollection>\n"
         "  </cc:Resources>\n"
         "</cc:CxF>\n";
}

ParseError cxf_parse_error(std::string_view text) {
  try {
    const SpectralTable t = read_cxf_text(text, "inline.cxf");
    ADD_FAILURE() << "no ParseError; read " << t.distributions.channel_count() << " spectra from\n" << text;
  } catch (const ParseError& e) {
    return e;
  }
  return ParseError("inline.cxf", 0, "no error");
}

void expect_error(std::string_view text, std::size_t line, const std::string& message) {
  const ParseError e = cxf_parse_error(text);
  EXPECT_EQ(e.file(), "inline.cxf");
  EXPECT_EQ(e.line(), line) << e.what();
  EXPECT_NE(e.message().find(message), std::string::npos) << "message\n  " << e.message() << "\nlacks\n  " << message;
}

TEST(CxfReader, ColorCheckerFromI1ProfilerKeepsItsSpectraAndColours) {
  const MultiSpectralDistributions& reference = colorchecker();
  ASSERT_EQ(reference.channel_count(), 24u);
  ASSERT_EQ(reference.wavelengths_nm().front(), 380.0);  // BabelColor: 380-730 nm, 10 nm
  const SpectralTable t = read_cxf_text(i1profiler_cxf(reference, 380, 10), "colorchecker.cxf");
  const auto& d = t.distributions;
  EXPECT_EQ(d.wavelengths_nm(), reference.wavelengths_nm());
  EXPECT_EQ(d.labels(), reference.labels());
  EXPECT_EQ(d.values(), reference.values());  // "{}" writes the shortest text that reads back exactly
  EXPECT_EQ(d.name(), "ColorChecker Classic");
  EXPECT_EQ(t.source, "colorchecker.cxf");
  EXPECT_TRUE(t.warnings.empty());
  EXPECT_EQ(t.metadata_value("format"), "cxf");
  EXPECT_EQ(t.metadata_value("creator"), "i1Profiler 3.8.1.19214");
  EXPECT_EQ(t.metadata_value("created"), "2024-03-02T14:21:07+01:00");
  EXPECT_EQ(t.metadata_value("description"), "ColorChecker Classic");
  EXPECT_EQ(t.metadata_value("color_specification"), "CSB5E54A7D");
  EXPECT_EQ(t.metadata_value("measurement_type"), "Spectrum_Reflectance");
  EXPECT_EQ(t.metadata_value("calibration_standard"), "XRGA");
  EXPECT_EQ(t.metadata_value("device"), "i1Pro 2");

  // The colours `specshade colour` computes are those of the CSV dataset.
  ColourSettings settings;
  const ColourCalculator calculator(illuminant("D65"), settings);
  const auto from_cxf = calculator.colours(d);
  const auto from_csv = calculator.colours(reference);
  ASSERT_EQ(from_cxf.size(), 24u);
  for (std::size_t i = 0; i < from_cxf.size(); ++i) {
    EXPECT_EQ(from_cxf[i].sample, from_csv[i].sample);
    EXPECT_TRUE(from_cxf[i].XYZ.isApprox(from_csv[i].XYZ, 1e-14)) << from_cxf[i].sample;
  }
  // And they are a ColorChecker's: white 9.5 (patch 19) has Y near 90 (BabelColor's average
  // reflectance is about 0.9 across the visible).
  EXPECT_NEAR(from_cxf[18].XYZ.y(), 90.0, 3.0);
}

TEST(CxfReader, ReadsThroughTheSpectralFileDispatcher) {
  const std::string text = i1profiler_cxf(colorchecker(), 380, 10);
  EXPECT_EQ(detect_spectral_file_format("chart.cxf", ""), SpectralFileFormat::Cxf);
  EXPECT_EQ(detect_spectral_file_format("CHART.CXF", "x"), SpectralFileFormat::Cxf);
  EXPECT_EQ(detect_spectral_file_format("chart.xml", text), SpectralFileFormat::Cxf);
  EXPECT_EQ(detect_spectral_file_format("chart", text), SpectralFileFormat::Cxf);
  EXPECT_EQ(detect_spectral_file_format("chart.txt", "\xEF\xBB\xBF" + text), SpectralFileFormat::Cxf);
  EXPECT_EQ(detect_spectral_file_format("chart.xml", "<!-- exported --><!DOCTYPE x [ <!ENTITY a \"b\"> ]>\n<CxF/>"),
            SpectralFileFormat::Cxf);
  // XML of another kind is not CxF; an extension that names a format wins over the content.
  EXPECT_EQ(detect_spectral_file_format("page.xml", "<?xml version=\"1.0\"?><html/>"), SpectralFileFormat::Csv);
  EXPECT_EQ(detect_spectral_file_format("chart.csv", text), SpectralFileFormat::Csv);
  EXPECT_EQ(detect_spectral_file_format("chart.ti3", text), SpectralFileFormat::Cgats);
  EXPECT_FALSE(has_cxf_root_element("<?xml version=\"1.0\"?>"));
  EXPECT_FALSE(has_cxf_root_element("<CxFile/>"));
  EXPECT_TRUE(has_cxf_root_element("<x:CxF xmlns:x=\"http://colorexchangeformat.com/CxF3-core\">"));

  test_support::TemporaryDirectory dir;
  const std::string path = dir.file("chart.xml");
  std::ofstream(path, std::ios::binary) << text;
  const SpectralTable t = read_spectral_file(path);
  EXPECT_EQ(t.metadata_value("format"), "cxf");
  EXPECT_EQ(t.distributions.channel_count(), 24u);
  EXPECT_EQ(read_cxf_file(path).distributions.values(), t.distributions.values());
  EXPECT_EQ(read_spectral_text(text, "chart.cxf").distributions.labels(), colorchecker().labels());
}

TEST(CxfReader, MatchesLocalNamesWhateverThePrefix) {
  // No prefix (default namespace), StartWL and Increment on the spectrum itself, no
  // ColorSpecification at all, values over several lines and in a CDATA section.
  const std::string text =
      "<CxF xmlns=\"http://colorexchangeformat.com/CxF3-core\"><Resources><ObjectCollection>\n"
      "<Object Name=\"grey\"><ColorValues><ReflectanceSpectrum StartWL=\"400\" Increment=\"20\">\n"
      "  0.5 0.5\n  0.5 <![CDATA[0.25]]></ReflectanceSpectrum></ColorValues></Object>\n"
      "</ObjectCollection></Resources></CxF>";
  const SpectralTable t = read_cxf_text(text, "plain.cxf");
  EXPECT_EQ(t.distributions.wavelengths_nm(), (std::vector<double>{400, 420, 440, 460}));
  EXPECT_EQ(t.distributions.channel("grey").values(), (std::vector<double>{0.5, 0.5, 0.5, 0.25}));
  EXPECT_FALSE(t.metadata_value("color_specification").has_value());
  EXPECT_EQ(t.distributions.name(), "plain.cxf");  // no Description

  // Another prefix.
  const std::string prefixed =
      "<x:CxF xmlns:x=\"http://colorexchangeformat.com/CxF3-core\"><x:Resources><x:ObjectCollection>"
      "<x:Object Name=\"a\"><x:ColorValues><x:ReflectanceSpectrum ColorSpecification=\"S\">0.1 0.2 0.3"
      "</x:ReflectanceSpectrum></x:ColorValues></x:Object></x:ObjectCollection><x:ColorSpecificationCollection>"
      "<x:ColorSpecification Id=\"S\"><x:MeasurementSpec><x:WavelengthRange StartWL=\"380.5\" Increment=\"5\"/>"
      "</x:MeasurementSpec></x:ColorSpecification></x:ColorSpecificationCollection></x:Resources></x:CxF>";
  EXPECT_EQ(read_cxf_text(prefixed, "x.cxf").distributions.wavelengths_nm(), (std::vector<double>{380.5, 385.5, 390.5}));
}

TEST(CxfReader, SeveralSpectraPerObjectAreLabelledByTheirSpecification) {
  // i1Profiler's M0/M1/M2 export: one spectrum per measurement condition, each with its own
  // specification; an object with one spectrum keeps its plain name; without Name the Id.
  const std::string text =
      "<cc:CxF xmlns:cc=\"http://colorexchangeformat.com/CxF3-core\"><cc:Resources><cc:ObjectCollection>\n"
      "<cc:Object ObjectType=\"Target\" Name=\"A1\" Id=\"1\"><cc:ColorValues>\n"
      "<cc:ReflectanceSpectrum ColorSpecification=\"M0\">0.1 0.2 0.3</cc:ReflectanceSpectrum>\n"
      "<cc:ReflectanceSpectrum ColorSpecification=\"M2\">0.11 0.21 0.31</cc:ReflectanceSpectrum>\n"
      "</cc:ColorValues></cc:Object>\n"
      "<cc:Object ObjectType=\"Target\" Id=\"2\"><cc:ColorValues>\n"
      "<cc:ReflectanceSpectrum ColorSpecification=\"M0\">0.4 0.5 0.6</cc:ReflectanceSpectrum>\n"
      "</cc:ColorValues></cc:Object>\n"
      "<cc:Object ObjectType=\"Standard\" Name=\"Lab only\" Id=\"3\"><cc:ColorValues>\n"
      "<cc:ColorCIELab ColorSpecification=\"M0\"><cc:L>50</cc:L><cc:A>0</cc:A><cc:B>0</cc:B></cc:ColorCIELab>\n"
      "</cc:ColorValues></cc:Object>\n"
      "</cc:ObjectCollection><cc:ColorSpecificationCollection>\n"
      "<cc:ColorSpecification Id=\"M0\"><cc:MeasurementSpec><cc:MeasurementType>Spectrum_Reflectance"
      "</cc:MeasurementType><cc:WavelengthRange StartWL=\"400\" Increment=\"10\"/></cc:MeasurementSpec>"
      "</cc:ColorSpecification>\n"
      "<cc:ColorSpecification Id=\"M2\"><cc:MeasurementSpec><cc:WavelengthRange StartWL=\"400\" Increment=\"10\"/>"
      "</cc:MeasurementSpec></cc:ColorSpecification>\n"
      "</cc:ColorSpecificationCollection></cc:Resources></cc:CxF>\n";
  const SpectralTable t = read_cxf_text(text, "m0m2.cxf");
  EXPECT_EQ(t.distributions.labels(), (std::vector<std::string>{"A1 (M0)", "A1 (M2)", "2"}));
  EXPECT_DOUBLE_EQ(t.distributions.channel("A1 (M2)")(410.0), 0.21);
  EXPECT_EQ(t.metadata_value("color_specification"), "M0, M2");
  EXPECT_EQ(t.metadata_value("measurement_type"), "Spectrum_Reflectance");
  ASSERT_EQ(t.warnings.size(), 1u);
  EXPECT_EQ(t.warnings[0], "m0m2.cxf:9: cc:Object 'Lab only' has no cc:ReflectanceSpectrum; skipped");
}

TEST(CxfReader, EndWlDeclaresTheNumberOfValues) {
  const std::string four = "<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum ColorSpecification=\"CS1\">"
                           "0.1 0.2 0.3 0.4</cc:ReflectanceSpectrum></cc:ColorValues></cc:Object>\n";
  EXPECT_EQ(read_cxf_text(small_cxf(four, "StartWL=\"400\" Increment=\"10\" EndWL=\"430\""), "a.cxf")
                .distributions.wavelengths_nm()
                .back(),
            430.0);
  expect_error(small_cxf(four, "StartWL=\"400\" Increment=\"10\" EndWL=\"700\""), 5,
               "cc:ReflectanceSpectrum of object 'a' has 4 values; expected 31 for 400-700 nm in 10 nm steps");
  expect_error(small_cxf(four, "StartWL=\"400\" Increment=\"10\" EndWL=\"435\""), 5,
               "do not make a whole number of steps");
}

TEST(CxfReader, MalformedInputNamesTheLineAndWhatWasExpected) {
  // XML syntax: the object's start tag is not closed before line 6 (pugixml's offset).
  expect_error(small_cxf("      <cc:Object Name=\"a\"\n      <cc:ColorValues/>\n"), 6, "malformed XML: ");
  expect_error("", 1, "malformed XML: No document element found; expected a CxF3 document");
  expect_error("<?xml version=\"1.0\"?>\n<html>\n</html>\n", 2, "root element is <html>; expected cc:CxF");

  // A spectrum references a specification that is not there.
  expect_error(small_cxf("<cc:Object Name=\"a\"><cc:ColorValues>\n"
                         "<cc:ReflectanceSpectrum ColorSpecification=\"CS9\">0.1</cc:ReflectanceSpectrum>\n"
                         "</cc:ColorValues></cc:Object>\n"),
               6,
               "cc:ReflectanceSpectrum references ColorSpecification 'CS9' which is not defined; expected a "
               "cc:ColorSpecification with Id='CS9'");
  // No wavelengths anywhere.
  expect_error(small_cxf("<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum>0.1</cc:ReflectanceSpectrum>"
                         "</cc:ColorValues></cc:Object>\n"),
               5, "cc:ReflectanceSpectrum of object 'a' has no StartWL and Increment (no ColorSpecification attribute)");
  expect_error(small_cxf("<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum ColorSpecification=\"CS1\">"
                         "0.1</cc:ReflectanceSpectrum></cc:ColorValues></cc:Object>\n",
                         "StartWL=\"400\""),
               5, "has no Increment (its cc:ColorSpecification 'CS1')");
  expect_error(small_cxf("<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum ColorSpecification=\"CS1\">"
                         "0.1</cc:ReflectanceSpectrum></cc:ColorValues></cc:Object>\n",
                         "StartWL=\"400\" Increment=\"0\""),
               5, "Increment is 0; expected a positive step in nm");
  expect_error(small_cxf("<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum ColorSpecification=\"CS1\">"
                         "0.1</cc:ReflectanceSpectrum></cc:ColorValues></cc:Object>\n",
                         "StartWL=\"four hundred\" Increment=\"10\""),
               9, "attribute StartWL: expected a number, found 'four hundred'");

  // Values: garbage, NaN, infinity, none; the line is that of the value.
  const auto object = [](const std::string& values) {
    return "<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum ColorSpecification=\"CS1\">" + values +
           "</cc:ReflectanceSpectrum></cc:ColorValues></cc:Object>\n";
  };
  expect_error(small_cxf(object("0.1 0.2\n0.3 0,4")), 6,
               "cc:ReflectanceSpectrum of object 'a', value 4: expected a number, found '0,4'");
  expect_error(small_cxf(object("0.1\nNaN")), 6, "value 2: 'NaN' is not a finite number");
  expect_error(small_cxf(object("\n\n-inf 0.1")), 7, "value 1: '-inf' is not a finite number");
  expect_error(small_cxf(object("1e999")), 5, "found '1e999', beyond the range of double");
  expect_error(small_cxf(object("  ")), 5, "holds no values; expected whitespace-separated reflectance factors");

  // Nothing to read.
  expect_error(small_cxf(""), 4, "no cc:Object in a cc:Resources/cc:ObjectCollection; expected CxF3 reflectance data");
  expect_error(small_cxf("<cc:Object Name=\"Lab\"><cc:ColorValues><cc:ColorCIELab/></cc:ColorValues></cc:Object>\n"), 4,
               "no cc:Object with a cc:ReflectanceSpectrum (1 objects without one); expected CxF3 reflectance data");
  expect_error("<CxF>\n</CxF>", 1, "no cc:Object in a cc:Resources/cc:ObjectCollection");

  // Spectra on different wavelengths are refused, not resampled.
  expect_error(small_cxf(object("0.1 0.2 0.3") + "<cc:Object Name=\"b\"><cc:ColorValues>\n"
                                                 "<cc:ReflectanceSpectrum ColorSpecification=\"CS1\" StartWL=\"380\">"
                                                 "0.1 0.2 0.3</cc:ReflectanceSpectrum></cc:ColorValues></cc:Object>\n"),
               7,
               "cc:ReflectanceSpectrum of object 'b' covers 380-400 nm in 10 nm steps (3 values), but that of object "
               "'a' (line 5) covers 400-420 nm in 10 nm steps (3 values); expected every spectrum on the same "
               "wavelengths");
  // Two specifications with one Id.
  const std::string twice = small_cxf(object("0.1"));
  const std::string duplicated =
      std::string(twice).insert(twice.find("    </cc:ColorSpecificationCollection>"),
                                "      <cc:ColorSpecification Id=\"CS1\"/>\n");
  expect_error(duplicated, 11, "cc:ColorSpecification Id='CS1' is defined twice (first at line 8)");
}

TEST(CxfReader, LineNumbersCountCrlfLineEndsAndSkipTheByteOrderMark) {
  std::string text = "\xEF\xBB\xBF" + small_cxf("<cc:Object Name=\"a\"><cc:ColorValues><cc:ReflectanceSpectrum "
                                                 "ColorSpecification=\"CS1\">0.1\n0.2 x</cc:ReflectanceSpectrum>"
                                                 "</cc:ColorValues></cc:Object>\n");
  for (std::size_t i = 0; (i = text.find('\n', i)) != std::string::npos; i += 2) text.insert(i, "\r");
  expect_error(text, 6, "value 3: expected a number, found 'x'");
}

TEST(CxfReader, ReadsEveryCxfFileOnThisMachine) {
  // Debian 12's argyll package ships no .cxf file (its ref/ folder holds CGATS and ICC
  // files only); other colour software installed here may.
  std::size_t read = 0;
  for (const char* dir : {"/usr/share/color", "/usr/share/argyllcms", "/usr/local/share/color"}) {
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) continue;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(dir, ec)) {
      std::string ext = entry.path().extension().string();
      if (ext != ".cxf" && ext != ".CXF") continue;
      try {
        const SpectralTable t = read_cxf_file(entry.path().string());
        EXPECT_GT(t.distributions.channel_count(), 0u) << entry.path();
        ++read;
      } catch (const ParseError& e) {
        // A file with only Lab values is valid CxF3 but has no spectra; anything else is a bug.
        EXPECT_NE(e.message().find("no cc:Object with a cc:ReflectanceSpectrum"), std::string::npos) << e.what();
      }
    }
  }
  if (read == 0) GTEST_SKIP() << "no .cxf files with spectra on this machine";
}

}  // namespace
}  // namespace specshade
