// The Jakob & Hanika (2019) coefficient tables as data files
// (spectral/upsampling/jakob2019_table_file.hpp): the shipped sRGB table is what
// `specshade upsample --write-jakob-table srgb` fits, it is read bit for bit, and malformed
// files are refused naming the file, the line and what was expected.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "file_contents.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/upsampling/jakob2019.hpp"
#include "spectral/upsampling/jakob2019_table_file.hpp"
#include "spectral/upsampling/upsampling_space.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::file_contents;
// Regenerating the sRGB table with the command its file names reproduces the shipped file:
// byte for byte with the compiler and machine that made it; to 1e-6 relative in every
// coefficient elsewhere (another compiler may round the fit's arithmetic differently). One of
// the table-fitting tests the sanitizer job leaves out (.ci/sanitizers).
TEST(SpectralUpsampling, Jakob2019RegeneratedSrgbTableReproducesTheShippedFile) {
  const test_support::TemporaryDirectory dir;
  const std::string path = dir.file("jakob2019_srgb.csv");
  const auto run = test_support::run_cli({"upsample", "--write-jakob-table", "srgb", path});
  ASSERT_EQ(run.status, 0) << run.err;
  const std::string regenerated = file_contents(path);
  const std::string_view shipped = dataset_text(jakob2019_table_path("srgb"));
  const UpsamplingSpace& space = upsampling_space("srgb");
  const Jakob2019Table fitted = read_jakob2019_table(regenerated, path, space);
  const std::vector<double>& expected = jakob2019_table("srgb").nodes();
  ASSERT_EQ(fitted.nodes().size(), expected.size());
  std::size_t identical = 0;
  double worst = 0.0;
  for (std::size_t n = 0; n < expected.size(); ++n) {
    identical += std::bit_cast<std::uint64_t>(fitted.nodes()[n]) == std::bit_cast<std::uint64_t>(expected[n]) ? 1 : 0;
    worst = std::max(worst, std::abs(fitted.nodes()[n] - expected[n]) / (1.0 + std::abs(expected[n])));
  }
  std::printf("regenerated srgb table: %s the shipped file; %zu of %zu coefficients bit-identical, largest "
              "difference %.3g relative\n",
              regenerated == shipped ? "byte for byte" : "not byte for byte", identical, expected.size(), worst);
  EXPECT_LE(worst, 1e-6);
}

// What the table file holds is what is read: written again, the shipped table gives its file.
TEST(Jakob2019TableFile, ShippedSrgbTableIsReadBitForBit) {
  const Jakob2019Table& table = jakob2019_table("srgb");
  EXPECT_EQ(jakob2019_table_text(table), dataset_text(jakob2019_table_path("srgb")));
  EXPECT_EQ(table.options(), Jakob2019Options{});
  EXPECT_GT(table.max_node_delta_E76(), 0.0);
  EXPECT_LT(table.max_node_delta_E76(), 1e-6);
  EXPECT_EQ(jakob2019_table_path("srgb"), "upsampling/jakob2019_srgb.csv");
  EXPECT_EQ(jakob2019_table_command("srgb"),
            "specshade upsample --write-jakob-table srgb data/upsampling/jakob2019_srgb.csv");
}

TEST(Jakob2019TableFile, RoundTripAndErrorsNameFileLineAndExpectation) {
  const UpsamplingSpace& space = upsampling_space("display-p3");
  const Jakob2019Options small{3, 1000.0};
  std::vector<double> nodes(3 * 27 * 3);
  for (std::size_t n = 0; n < nodes.size(); ++n) nodes[n] = std::ldexp(std::sin(double(n) + 0.5), int(n % 40) - 20);
  const std::string text = jakob2019_table_text(Jakob2019Table(space, small, nodes, 1.25e-9));
  const Jakob2019Table back = read_jakob2019_table(text, "t.csv", space, small);
  EXPECT_EQ(back.nodes(), nodes);  // 17 significant digits: every double as it was
  EXPECT_EQ(back.max_node_delta_E76(), 1.25e-9);
  EXPECT_EQ(back.node(2, 1, 0, 2), Eigen::Vector3d(nodes[3 * 65], nodes[3 * 65 + 1], nodes[3 * 65 + 2]));

  const std::size_t header_line = 10;  // 9 '#' lines, then the header
  const auto error = [&](const std::string& bad, const Jakob2019Options& options = Jakob2019Options{3, 1000.0}) {
    try {
      read_jakob2019_table(bad, "t.csv", space, options);
      ADD_FAILURE() << "no error";
      return ParseError("t.csv", 0, "no error");
    } catch (const ParseError& e) {
      EXPECT_EQ(e.file(), "t.csv");
      return e;
    }
  };
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string out = text;
    const std::size_t at = out.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return out.replace(at, from.size(), to);
  };
  const auto row_at = [&](std::size_t line) {  // the offset of a 1-based line
    std::size_t at = 0;
    for (std::size_t l = 1; l < line; ++l) at = text.find('\n', at) + 1;
    return at;
  };

  ParseError e = error(text, Jakob2019Options{});
  EXPECT_EQ(e.line(), 7u);
  EXPECT_EQ(e.message(), "resolution is '3'; expected '16' (the table of display-p3 with this build's settings; make it "
                         "again with `specshade upsample --write-jakob-table display-p3 "
                         "data/upsampling/jakob2019_display-p3.csv`)");
  EXPECT_EQ(error(text, Jakob2019Options{3, 10.0}).line(), 8u);  // infrared_weight
  e = error(replaced("# space: display-p3", "# space: srgb"));
  EXPECT_EQ(e.line(), 6u);
  EXPECT_EQ(e.message().rfind("space is 'srgb'; expected 'display-p3'", 0), 0u) << e.what();
  e = error(replaced("# kind: jakob2019-coefficients\n", ""));
  EXPECT_EQ(e.line(), 0u);
  EXPECT_EQ(e.message(), "no '# kind:' line; expected '# kind: jakob2019-coefficients' above the header");
  e = error(replaced("l,k,j,i,c0,c1,c2", "l,k,j,i,c0,c1"));
  EXPECT_EQ(e.line(), header_line);
  EXPECT_EQ(e.message(), "expected the header 'l,k,j,i,c0,c1,c2'");
  e = error(replaced("\n0,0,0,1,", "\n0,0,1,0,"));
  EXPECT_EQ(e.line(), header_line + 2);
  EXPECT_EQ(e.message(),
            "found node l=0,k=0,j=1,i=0; expected l=0,k=0,j=0,i=1 (rows in the order l, k, j, i, i fastest)");
  std::string bad = text;
  bad.replace(row_at(header_line + 3), row_at(header_line + 4) - row_at(header_line + 3), "0,0,0,2,0.5,x1,3\n");
  e = error(bad);
  EXPECT_EQ(e.line(), header_line + 3);
  EXPECT_EQ(e.message(), "column c1: expected a number, found 'x1'");
  bad = text;
  bad.insert(row_at(header_line + 4), "0,0,1,0,1,2\n");
  e = error(bad);
  EXPECT_EQ(e.line(), header_line + 4);
  EXPECT_EQ(e.message(), "expected 7 fields l,k,j,i,c0,c1,c2, found 6");
  e = error(text.substr(0, row_at(header_line + 81)));
  EXPECT_EQ(e.line(), header_line + 80);
  EXPECT_EQ(e.message(), "the table ends after 80 of its 81 rows (3 x 3^3 nodes)");
  e = error(text + "# a comment\n2,2,2,2,1,2,3\n");
  EXPECT_EQ(e.line(), header_line + 83);
  EXPECT_EQ(e.message(), "more rows than the 81 of 3 x 3^3 nodes; expected the end of the file");
  EXPECT_NO_THROW(read_jakob2019_table(text + "\n# the end\n", "t.csv", space, small));
}

}  // namespace
}  // namespace specshade
