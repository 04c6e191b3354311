// `specshade colour` driven in-process: output shape, options, and errors with exit status.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "cli_run.hpp"
#include "spectral/datasets.hpp"
#include "spectral/io/spectral_file.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

using test_support::run_cli;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("#", 0) == 0) continue;  // the settings
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// The rows of one illuminant's output without its illuminant column: sample, X, Y, Z, ...
std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  auto rows = csv_rows(text);
  EXPECT_EQ(rows.at(0).at(1), "illuminant");
  for (auto& row : rows) row.erase(row.begin() + 1);
  return rows;
}

TEST(CliColour, DefaultPrintsTheColorCheckerUnderD65) {
  const auto r = run_cli({"colour"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out.rfind("# illuminant: D65\n# observer: cie1931-2\n# method: astm-e308\n", 0), 0u) << r.out;
  const auto raw = csv_rows(r.out);
  EXPECT_EQ(raw[0], (std::vector<std::string>{"sample", "illuminant", "X", "Y", "Z", "x", "y", "L", "a", "b", "R", "G", "B",
                                              "out_of_gamut"}));
  EXPECT_EQ(raw[1][1], "D65");
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 25u);
  EXPECT_EQ(rows[1][0], "dark_skin");
  EXPECT_EQ(rows[19][0], "white_9.5");
  // white 9.5 is nearly neutral: a*, b* small and sRGB (D65 white) nearly grey.
  EXPECT_LT(std::abs(std::stod(rows[19][7])), 2.0);
  EXPECT_LT(std::abs(std::stod(rows[19][8])), 3.0);
}

// Matches the colour-science ASTM E308 10 nm reference (tests/reference, 1e-6 is checked in
// the tristimulus tests; here the CLI's 10 significant digits are the limit).
TEST(CliColour, ReproducesTheASTME308ReferenceThroughTheCommandLine) {
  const auto r = run_cli({"colour", "--range", "380-780", "--interval", "10"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(r.out);
  // dark skin: (11.1472927372, 10.0727608450, 6.8027835111), colour-science 0.4.6.
  EXPECT_NEAR(std::stod(rows[1][1]), 11.1472927372, 1e-6);
  EXPECT_NEAR(std::stod(rows[1][2]), 10.0727608450, 1e-6);
  EXPECT_NEAR(std::stod(rows[1][3]), 6.8027835111, 1e-6);
}

TEST(CliColour, EmissiveNormalisesToY100) {
  const auto r = run_cli({"colour", "--emissive", "--method", "integration", "--interval", "1", "--range", "360-830",
                          std::string(SPECSHADE_SOURCE_DIR) + "/data/illuminants/cie_d65.csv"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_NEAR(std::stod(rows[1][2]), 100.0, 1e-9);
  // CIE 015:2018 Table 11.3: D65, 2°: x = 0.31272, y = 0.32903.
  EXPECT_NEAR(std::stod(rows[1][4]), 0.31272, 5e-5);
  EXPECT_NEAR(std::stod(rows[1][5]), 0.32903, 5e-5);
  // D65 is the sRGB white: RGB (1, 1, 1) to the difference between the tabulated D65 and
  // the sRGB white (0.3127, 0.3290).
  for (int c = 9; c <= 11; ++c) EXPECT_NEAR(std::stod(rows[1][static_cast<std::size_t>(c)]), 1.0, 1e-3);
}

TEST(CliColour, CIERGBFlagsNegativeLobesInsteadOfClipping) {
  // The CIE RGB system cannot show a 500 nm band without a negative red (r̄ < 0 there); the
  // ColorChecker's neutrals come along for the R = G = B check.
  const test_support::TemporaryDirectory dir;
  const std::string band = dir.file("band.csv");
  {
    std::ofstream f(band);
    f << "wavelength_nm,band_500\n";
    for (int w = 380; w <= 780; w += 5) f << w << "," << (w >= 490 && w <= 510 ? 1 : 0) << "\n";
  }
  const auto r = run_cli({"colour", "--space", "cie-rgb", "--illuminant", "E", "--method", "integration", "colorchecker", band});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = parse_csv(r.out);
  ASSERT_EQ(rows.size(), 26u);
  EXPECT_LT(std::stod(rows[25][9]), 0.0);
  bool any_negative_flagged = false;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const bool negative = std::stod(rows[i][9]) < 0 || std::stod(rows[i][10]) < 0 || std::stod(rows[i][11]) < 0;
    if (negative) {
      EXPECT_EQ(rows[i][12], "1") << rows[i][0];
      any_negative_flagged = true;
    }
  }
  EXPECT_TRUE(any_negative_flagged);
  // Under E a neutral has R = G = B in the CIE RGB system (equal-energy white).
  const auto& neutral = rows[21];  // colorchecker:neutral_6.5
  EXPECT_EQ(neutral[0], "colorchecker:neutral_6.5");
  EXPECT_NEAR(std::stod(neutral[9]) / std::stod(neutral[10]), 1.0, 0.03);
}

TEST(CliColour, DaylightOfAnyTemperatureAndJson) {
  const auto r = run_cli({"colour", "--illuminant", "D5000", "--format", "json", "colorchecker-ohta"});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("\"illuminant\": \"D5000\""), std::string::npos);
  EXPECT_NE(r.out.find("\"sample\": \"dark_skin\""), std::string::npos);
}

TEST(CliColour, ErrorsNameTheProblemAndExitNonZero) {
  struct Case {
    std::vector<std::string> args;
    int status;
    std::string message;
  };
  const Case cases[] = {
      {{"colour", "--illuminant", "D65x"}, 1, "unknown illuminant 'D65x'"},
      {{"colour", "--illuminant", "D3000"}, 1, "4000-25000 K"},
      {{"colour", "--range", "780-360"}, 1, "--range: START must be below END"},
      {{"colour", "--range", "abc"}, 1, "--range: expected START-END"},
      {{"colour", "--interval", "8", "--method", "integration"}, 1, "does not divide"},
      {{"colour", "--interval", "7"}, 1, "ASTM E308 is defined for 1, 5, 10 and 20 nm"},
      {{"colour", "--observer", "cie2100"}, 2, "--observer"},
      {{"colour", "--space", "cie-rgb", "--observer", "cie1964-10"}, 1, "cie1931-2"},
      {{"colour", "/no/such/file.csv"}, 1, "/no/such/file.csv"},
      {{"colour", "-o", "/no/such/dir/out.csv"}, 1, "does not exist"},
      {{"frobnicate"}, 2, "subcommand"},
  };
  for (const auto& c : cases) {
    const auto r = run_cli(c.args);
    EXPECT_EQ(r.status, c.status) << c.args.back();
    EXPECT_NE(r.err.find(c.message), std::string::npos) << "stderr: " << r.err;
    EXPECT_TRUE(r.out.empty()) << c.args.back();
  }
}

TEST(CliColour, OutputFileIsWrittenAtomicallyAndKeptOnFailure) {
  const test_support::TemporaryDirectory dir;
  const std::string path = dir.file("out.csv");
  ASSERT_EQ(run_cli({"colour", "-o", path}).status, 0);
  std::ifstream first(path);
  const std::string before((std::istreambuf_iterator<char>(first)), {});
  EXPECT_NE(before.find("\nsample,illuminant,X,Y,Z"), std::string::npos);
  // A failing run (unknown illuminant) leaves the earlier output intact.
  EXPECT_EQ(run_cli({"colour", "--illuminant", "nope", "-o", path}).status, 1);
  std::ifstream second(path);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(second)), {}), before);
  EXPECT_EQ(dir.entries(), std::set<std::string>{"out.csv"});  // no temporary file left
}

// --format cgats: the spectra and the computed fields as Argyll writes them, read back by the
// project's CGATS reader with the same spectra; several illuminants and CGATS are refused.
TEST(CliColour, CgatsOutputReadsBack) {
  const test_support::TemporaryDirectory dir;
  const auto r = run_cli({"colour", "--format", "cgats", "colorchecker-ohta", "-o", dir.file("cc.ti3")});
  ASSERT_EQ(r.status, 0) << r.err;
  const SpectralTable table = read_spectral_file(dir.file("cc.ti3"));
  const auto& ohta = dataset("reflectances/colorchecker_ohta.csv").distributions;
  EXPECT_EQ(table.distributions.labels(), ohta.labels());
  EXPECT_LE((table.distributions.values() - ohta.values()).cwiseAbs().maxCoeff(), 1e-12);
  std::ifstream in(dir.file("cc.ti3"));
  const std::string text((std::istreambuf_iterator<char>(in)), {});
  EXPECT_NE(text.find("XYZ_X XYZ_Y XYZ_Z LAB_L LAB_A LAB_B"), std::string::npos);
  EXPECT_EQ(run_cli({"colour", "--format", "cgats", "--illuminant", "D65,A"}).status, 1);
}

TEST(CliColour, SeveralIlluminantsGiveARowPerSampleAndIlluminant) {
  const auto r = run_cli({"colour", "--illuminant", "D65,a,FL11", "colorchecker-ohta"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(r.out);
  ASSERT_EQ(rows.size(), 1u + 24u * 3u);
  EXPECT_EQ(rows[1][0], "dark_skin");
  EXPECT_EQ(rows[1][1], "D65");
  EXPECT_EQ(rows[2][1], "a");
  EXPECT_EQ(rows[3][1], "FL11");
  EXPECT_EQ(rows[4][0], "light_skin");
  const auto single = csv_rows(run_cli({"colour", "--illuminant", "F11", "colorchecker-ohta"}).out);
  EXPECT_EQ(std::vector<std::string>(rows[3].begin() + 2, rows[3].end()),
            std::vector<std::string>(single[1].begin() + 2, single[1].end()));  // FL11 is F11
  const auto typo = run_cli({"colour", "--observer", "1964_1O"});
  EXPECT_EQ(typo.status, 2);
  EXPECT_NE(typo.err.find("did you mean '1964_10'?"), std::string::npos) << typo.err;
}

}  // namespace
}  // namespace specshade::cli
