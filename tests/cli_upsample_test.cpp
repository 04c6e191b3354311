// `specshade upsample` driven in-process: the spectra it writes, read back by `colour`, give
// the input RGB again; malformed input and options fail with the documented exit status.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

using test_support::run_cli;

void write_file(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

// Linear R, G, B of each data row of `colour`'s CSV: the 4th, 3rd and 2nd cells from the end
// (before out_of_gamut; sample names may hold quoted commas, so counted from the end).
std::vector<std::vector<double>> colour_rgb(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    if (header) {
      header = false;
      continue;
    }
    std::vector<std::string> cells;
    std::stringstream s(line);
    std::string cell;
    while (std::getline(s, cell, ',')) cells.push_back(cell);
    const std::size_t n = cells.size();
    rows.push_back({std::stod(cells.at(n - 4)), std::stod(cells.at(n - 3)), std::stod(cells.at(n - 2))});
  }
  return rows;
}

TEST(CliUpsample, SpectraReadBackByColourGiveTheInputRgb) {
  test_support::TemporaryDirectory dir;
  const std::string input = dir.file("materials.csv");
  write_file(input, "name,r,g,b\n# a comment\nbrick,0.45,0.12,0.06\nsky,0.2,0.35,0.7\nwhite,1,1,1\nblack,0,0,0\n");
  const std::vector<std::vector<double>> expected{{0.45, 0.12, 0.06}, {0.2, 0.35, 0.7}, {1, 1, 1}, {0, 0, 0}};
  for (const std::string method : {"jakob2019", "mallett2019", "smits1999"}) {
    const std::string spectra = dir.file(method + ".csv");
    const auto up = run_cli({"upsample", input, "--space", "srgb", "--method", method, "-o", spectra});
    ASSERT_EQ(up.status, 0) << up.err;
    std::ifstream in(spectra);
    std::string header;
    std::getline(in, header);
    EXPECT_EQ(header, "wavelength_nm,brick,sky,white,black");
    std::string first;
    std::getline(in, first);
    EXPECT_EQ(first.rfind("360,", 0), 0u) << first;
    // Read back at 1 nm over 360-830 by summation: the convention the spectra were fitted in
    // up to the published sRGB matrix (colour's) against the integrated white (~1e-4).
    const auto back = run_cli({"colour", spectra, "--space", "srgb", "--illuminant", "D65", "--method", "integration",
                               "--interval", "1", "--range", "360-830"});
    ASSERT_EQ(back.status, 0) << back.err;
    const auto rgb = colour_rgb(back.out);
    ASSERT_EQ(rgb.size(), expected.size()) << back.out;
    // Jakob 2019 is fitted in this convention (ΔE00 <= 1e-3); Mallett's bases reproduce sRGB
    // to ~1e-3 (fitted at 5 nm over 380-780 nm), Smits' to a few 1e-2 (10 bins, his CMFs).
    const double tolerance = method == "jakob2019" ? 1e-3 : (method == "mallett2019" ? 5e-3 : 0.06);
    for (std::size_t i = 0; i < expected.size(); ++i)
      for (int c = 0; c < 3; ++c) EXPECT_NEAR(rgb[i][c], expected[i][c], tolerance) << method << " row " << i << " channel " << c;
  }
}

TEST(CliUpsample, RgbOptionWritesToStandardOutputNamedByTheTriple) {
  const auto r = run_cli({"upsample", "--rgb", "0.25,0.5,0.75", "--interval", "10"});
  ASSERT_EQ(r.status, 0) << r.err;
  std::istringstream in(r.out);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "wavelength_nm,\"0.25,0.5,0.75\"");
  std::size_t rows = 0;
  std::string line;
  while (std::getline(in, line)) ++rows;
  EXPECT_EQ(rows, 48u);  // 360, 370, ..., 830
}

TEST(CliUpsample, ErrorsExitWithStatus) {
  test_support::TemporaryDirectory dir;
  // Usage errors: 2.
  EXPECT_EQ(run_cli({"upsample"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--rgb", "0.1,0.2"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--rgb", "0.1,0.2,1.5"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--rgb", "0.1,nan,0.3"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--rgb", "0.1,0.2,0.3", "--method", "pbrt"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--rgb", "0.1,0.2,0.3", "--space", "adobe-rgb"}).status, 2);
  const std::string good = dir.file("good.csv");
  write_file(good, "a,0.1,0.2,0.3\n");
  EXPECT_EQ(run_cli({"upsample", good, "--rgb", "0.1,0.2,0.3"}).status, 2);
  // --write-jakob-table SPACE OUT (tests/jakob2019_table_file_test.cpp runs it): a space it
  // knows, both arguments, and nothing to upsample beside it.
  EXPECT_EQ(run_cli({"upsample", "--write-jakob-table", "adobe-rgb", dir.file("t.csv")}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--write-jakob-table", "srgb"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--write-jakob-table", "srgb", dir.file("t.csv"), "--rgb", "0.1,0.2,0.3"}).status, 2);
  EXPECT_EQ(run_cli({"upsample", "--write-jakob-table", "srgb", dir.file("missing/t.csv")}).status, 1);
  // Input errors: 1, with file and line.
  const std::string bad = dir.file("bad.csv");
  write_file(bad, "name,r,g,b\na,0.1,0.2,0.3\nb,0.1,x,0.3\n");
  const auto r = run_cli({"upsample", bad});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("bad.csv:3:"), std::string::npos) << r.err;
  write_file(bad, "a,0.1,0.2,1.2\n");
  EXPECT_EQ(run_cli({"upsample", bad}).status, 1);
  write_file(bad, "a,0.1,0.2\n");
  EXPECT_NE(run_cli({"upsample", bad}).err.find("bad.csv:1:"), std::string::npos);
  write_file(bad, "a,0.1,0.2,0.3\na,0.3,0.2,0.1\n");
  EXPECT_EQ(run_cli({"upsample", bad}).status, 1);
  EXPECT_EQ(run_cli({"upsample", dir.file("missing.csv")}).status, 1);
  // A method defined for sRGB only, asked for another space: 1.
  EXPECT_EQ(run_cli({"upsample", "--rgb", "0.1,0.2,0.3", "--space", "rec2020", "--method", "smits1999"}).status, 1);
}

}  // namespace
}  // namespace specshade::cli
