// The report toolkit: ΔE00 images (colour_error), error statistics, heat maps, SVG charts,
// base64 and the self-contained HTML report. ReportHtml.WritesSampleReportForTheBrowserTest
// also writes the sample report that tests/report_browser_test.sh opens in Chromium.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <string>
#include <vector>

#include "numeric_constants.hpp"
#include "occurrences.hpp"
#include "report/base64.hpp"
#include "analysis/colour_error.hpp"
#include "analysis/error_statistics.hpp"
#include "report/heat_map.hpp"
#include "image/text_renderer.hpp"
#include "report/html_report.hpp"
#include "image/image.hpp"
#include "image/png_io.hpp"
#include "report/svg_plot.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/colour/colour_models.hpp"
#include "spectral/colour/colour_space.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

using test_support::count_of;
using test_support::kInf;
using test_support::kNaN;
namespace fs = std::filesystem;


// ---- a tiny XML well-formedness check: balanced tags, quoted attributes, valid entities ----

bool valid_entity(const std::string& text, std::size_t at) {  // text[at] == '&'
  const auto end = text.find(';', at);
  if (end == std::string::npos || end - at > 8) return false;
  const std::string name = text.substr(at + 1, end - at - 1);
  if (name == "amp" || name == "lt" || name == "gt" || name == "quot" || name == "apos") return true;
  if (name.size() >= 2 && name[0] == '#')
    return name.find_first_not_of("0123456789", 1) == std::string::npos;
  return false;
}

// Empty when well-formed, else what is wrong.
std::string xml_problem(const std::string& text) {
  std::vector<std::string> open;
  int roots = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '&') {
      if (!valid_entity(text, i)) return "bad entity at " + std::to_string(i);
      ++i;
      continue;
    }
    if (c != '<') {
      if (open.empty() && c != ' ' && c != '\n' && c != '\t' && c != '\r')
        return "text outside the root at " + std::to_string(i);
      ++i;
      continue;
    }
    if (text.compare(i, 4, "<!--") == 0) {
      const auto end = text.find("-->", i);
      if (end == std::string::npos) return "unterminated comment";
      i = end + 3;
      continue;
    }
    if (text.compare(i, 2, "<?") == 0) {
      const auto end = text.find("?>", i);
      if (end == std::string::npos) return "unterminated processing instruction";
      i = end + 2;
      continue;
    }
    const bool closing = text.compare(i, 2, "</") == 0;
    std::size_t j = i + (closing ? 2 : 1);
    const std::size_t name_start = j;
    while (j < text.size() && (std::isalnum(static_cast<unsigned char>(text[j])) || text[j] == '-' ||
                               text[j] == ':' || text[j] == '_'))
      ++j;
    const std::string name = text.substr(name_start, j - name_start);
    if (name.empty()) return "tag without a name at " + std::to_string(i);
    // Attributes: name="value" pairs up to '>' or '/>'.
    bool self_closing = false;
    for (;;) {
      while (j < text.size() && std::isspace(static_cast<unsigned char>(text[j]))) ++j;
      if (j >= text.size()) return "unterminated tag <" + name;
      if (text[j] == '>') {
        ++j;
        break;
      }
      if (text.compare(j, 2, "/>") == 0 && !closing) {
        self_closing = true;
        j += 2;
        break;
      }
      if (closing) return "attributes in a closing tag </" + name;
      const std::size_t attribute_start = j;
      while (j < text.size() && text[j] != '=' && !std::isspace(static_cast<unsigned char>(text[j])) &&
             text[j] != '>')
        ++j;
      if (j == attribute_start || j >= text.size() || text[j] != '=')
        return "attribute without a value in <" + name;
      ++j;
      if (j >= text.size() || (text[j] != '"' && text[j] != '\'')) return "unquoted attribute in <" + name;
      const char quote = text[j];
      const auto end = text.find(quote, j + 1);
      if (end == std::string::npos) return "unterminated attribute in <" + name;
      for (std::size_t k = j + 1; k < end; ++k) {
        if (text[k] == '<') return "'<' in an attribute of <" + name;
        if (text[k] == '&' && !valid_entity(text, k)) return "bad entity in an attribute of <" + name;
      }
      j = end + 1;
    }
    if (closing) {
      if (open.empty() || open.back() != name)
        return "</" + name + "> does not close " + (open.empty() ? "" : open.back());
      open.pop_back();
    } else if (!self_closing) {
      if (open.empty()) ++roots;
      open.push_back(name);
    } else if (open.empty()) {
      ++roots;
    }
    i = j;
  }
  if (!open.empty()) return "<" + open.back() + "> is not closed";
  if (roots != 1) return std::to_string(roots) + " root elements";
  return "";
}

// The points attribute of each <polyline>.
std::vector<std::string> polyline_points(const std::string& svg) {
  std::vector<std::string> result;
  for (auto at = svg.find("<polyline"); at != std::string::npos; at = svg.find("<polyline", at + 1)) {
    const auto start = svg.find("points=\"", at) + 8;
    result.push_back(svg.substr(start, svg.find('"', start) - start));
  }
  return result;
}

std::vector<std::uint8_t> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<std::uint8_t>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string temp_path(const std::string& name) {
  return (fs::temp_directory_path() / ("specshade_report_" + std::to_string(::getpid()) + "_" + name)).string();
}

// ---- colour_error ----

TEST(ReportColourError, IdenticalImagesGiveZero) {
  ImageRGB image(7, 5);
  for (int y = 0; y < 5; ++y)
    for (int x = 0; x < 7; ++x)
      image.at(x, y) = Eigen::Array3f(0.1f * static_cast<float>(x), 0.2f * static_cast<float>(y), 0.3f);
  const DeltaEImage result = delta_E00_image(image, image, cie_rgb_display_white_XYZ());
  ASSERT_EQ(result.delta_E.size(), 35u);
  EXPECT_EQ(result.non_finite_count, 0u);
  for (double d : result.delta_E) EXPECT_EQ(d, 0.0);
}

TEST(ReportColourError, KnownPairEqualsDeltaE2000OfIndependentLab) {
  // Values exact in float, so the independent computation sees the same numbers.
  const Eigen::Vector3d a(0.25, 0.5, 0.125);
  const Eigen::Vector3d b(0.3125, 0.4375, 0.1875);
  ImageRGB reference(2, 1);
  ImageRGB test(2, 1);
  reference.at(0, 0) = a.cast<float>().array();
  test.at(0, 0) = b.cast<float>().array();
  reference.at(1, 0) = Eigen::Array3f(0.5f, 0.5f, 0.5f);
  test.at(1, 0) = Eigen::Array3f(0.5f, 0.5f, 0.5f);
  // CIE 1931 RGB -> XYZ (CIE 015:2018), written out here.
  Eigen::Matrix3d M;
  M << 0.49, 0.31, 0.20, 0.17697, 0.81240, 0.01063, 0.00, 0.01, 0.99;
  const Eigen::Vector3d white(1.0, 1.0, 1.0);
  const Eigen::Vector3d Lab_a = XYZ_to_Lab(M * a, white);
  const Eigen::Vector3d Lab_b = XYZ_to_Lab(M * b, white);
  const DeltaEImage result = delta_E00_image(reference, test, white);
  EXPECT_NEAR(result.delta_E[0], delta_E_CIE2000(Lab_a, Lab_b), 1e-12);
  EXPECT_GT(result.delta_E[0], 1.0);
  EXPECT_EQ(result.delta_E[1], 0.0);
  EXPECT_LT((CIE_RGB_to_Lab(a.array(), white) - Lab_a).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(ReportColourError, DisplayWhiteIsLightness100) {
  const Eigen::Vector3d Lab = CIE_RGB_to_Lab(Eigen::Array3d(1, 1, 1), cie_rgb_display_white_XYZ());
  EXPECT_NEAR(Lab[0], 100.0, 1e-9);
  EXPECT_NEAR(Lab[1], 0.0, 1e-9);
  EXPECT_NEAR(Lab[2], 0.0, 1e-9);
}

TEST(ReportColourError, NonFinitePixelsGiveZeroAndAreCounted) {
  ImageRGB reference(3, 1, Eigen::Array3f(0.2f, 0.3f, 0.4f));
  ImageRGB test(3, 1, Eigen::Array3f(0.4f, 0.3f, 0.2f));
  reference.at(0, 0)[1] = std::numeric_limits<float>::quiet_NaN();
  test.at(2, 0)[2] = std::numeric_limits<float>::infinity();
  const DeltaEImage result = delta_E00_image(reference, test, cie_rgb_display_white_XYZ());
  EXPECT_EQ(result.non_finite_count, 2u);
  EXPECT_EQ(result.delta_E[0], 0.0);
  EXPECT_GT(result.delta_E[1], 1.0);
  EXPECT_EQ(result.delta_E[2], 0.0);
}

TEST(ReportColourError, RejectsMismatchedSizesAndBadWhites) {
  EXPECT_THROW(delta_E00_image(ImageRGB(2, 2), ImageRGB(2, 3), cie_rgb_display_white_XYZ()), InvalidArgument);
  EXPECT_THROW(delta_E00_image(ImageRGB(2, 2), ImageRGB(2, 2), Eigen::Vector3d(1, 0, 1)), InvalidArgument);
  EXPECT_THROW(CIE_RGB_to_Lab(Eigen::Array3d(kNaN, 0, 0), cie_rgb_display_white_XYZ()), InvalidArgument);
}

// ---- error_statistics ----

TEST(ReportStatistics, KnownVectorByHand) {
  // Sorted: 0.2 0.5 0.8 1.0 1.2 1.5 2.5 3.0 4.0 5.0 (n = 10, sum 19.7).
  const std::vector<double> values = {0.5, 1.5, 2.5, 0.2, 3.0, 1.0, 4.0, 0.8, 1.2, 5.0};
  const ErrorStatistics s = error_statistics(values);
  EXPECT_EQ(s.count, 10u);
  EXPECT_NEAR(s.mean, 1.97, 1e-12);
  EXPECT_NEAR(s.median, 1.35, 1e-12);  // rank 4.5: (1.2 + 1.5) / 2
  EXPECT_NEAR(s.p95, 4.55, 1e-12);     // rank 8.55: 4.0 + 0.55 (5.0 - 4.0), numpy's default
  EXPECT_NEAR(s.p99, 4.91, 1e-12);     // rank 8.91
  EXPECT_EQ(s.max, 5.0);
  EXPECT_NEAR(s.share_above_1, 0.6, 1e-15);  // 1.0 itself is not above 1
  EXPECT_EQ(s.threshold, 2.0);
  EXPECT_NEAR(s.share_above_threshold, 0.4, 1e-15);
  EXPECT_NEAR(error_statistics(values, {}, 3.0).share_above_threshold, 0.2, 1e-15);  // 3.0 is not above 3
}

TEST(ReportStatistics, PercentileMatchesNumpyLinear) {
  const std::vector<double> sorted = {1.0, 2.0, 4.0, 8.0};
  EXPECT_EQ(percentile_linear(sorted, 0.0), 1.0);
  EXPECT_EQ(percentile_linear(sorted, 100.0), 8.0);
  EXPECT_NEAR(percentile_linear(sorted, 50.0), 3.0, 1e-15);   // numpy.percentile([1,2,4,8], 50)
  EXPECT_NEAR(percentile_linear(sorted, 90.0), 6.8, 1e-12);   // rank 2.7
  EXPECT_EQ(percentile_linear(std::vector<double>{7.0}, 95.0), 7.0);
  EXPECT_EQ(percentile_linear({}, 50.0), 0.0);
  EXPECT_THROW(percentile_linear(sorted, 101.0), InvalidArgument);
  EXPECT_THROW(percentile_linear(sorted, kNaN), InvalidArgument);
}

TEST(ReportStatistics, MaskSelectsCoveredPixels) {
  const std::vector<double> values = {0.5, 1.5, 2.5, 100.0, 200.0};
  const std::vector<std::uint8_t> mask = {1, 1, 1, 0, 0};
  const ErrorStatistics s = error_statistics(values, mask);
  EXPECT_EQ(s.count, 3u);
  EXPECT_NEAR(s.mean, 1.5, 1e-15);
  EXPECT_NEAR(s.median, 1.5, 1e-15);
  EXPECT_NEAR(s.p95, 2.4, 1e-12);  // rank 1.9
  EXPECT_EQ(s.max, 2.5);
  EXPECT_NEAR(s.share_above_1, 2.0 / 3.0, 1e-15);
  // Any non-zero byte selects.
  EXPECT_EQ(error_statistics(values, std::vector<std::uint8_t>{0, 0, 0, 255, 0}).max, 100.0);
  EXPECT_THROW(error_statistics(values, std::vector<std::uint8_t>{1, 1}), InvalidArgument);
}

TEST(ReportStatistics, EmptyAndNonFinite) {
  const ErrorStatistics empty = error_statistics({});
  EXPECT_EQ(empty.count, 0u);
  EXPECT_EQ(empty.mean, 0.0);
  EXPECT_EQ(empty.median, 0.0);
  EXPECT_EQ(empty.p95, 0.0);
  EXPECT_EQ(empty.max, 0.0);
  EXPECT_EQ(empty.share_above_1, 0.0);
  const std::vector<double> values = {1.0, 3.0};
  const ErrorStatistics none = error_statistics(values, std::vector<std::uint8_t>{0, 0});
  EXPECT_EQ(none.count, 0u);
  EXPECT_EQ(none.max, 0.0);
  const std::vector<double> with_nan = {kNaN, 2.0, kInf, 4.0};
  const ErrorStatistics s = error_statistics(with_nan);
  EXPECT_EQ(s.count, 2u);
  EXPECT_EQ(s.non_finite_count, 2u);
  EXPECT_EQ(s.mean, 3.0);
  const std::vector<double> huge = {1e308, 1e308, 1e308};
  EXPECT_EQ(error_statistics(huge).mean, 1e308);  // no overflow to infinity
}

// ---- heat_map ----

TEST(ReportHeatMap, EndsAreTheColourMapsEnds) {
  // matplotlib _viridis_data[0] and [255].
  const Eigen::Array3f first(0.267004f, 0.004874f, 0.329415f);
  const Eigen::Array3f last(0.993248f, 0.906157f, 0.143936f);
  EXPECT_TRUE(viridis(0.0).isApprox(first, 1e-6f));
  EXPECT_TRUE(viridis(1.0).isApprox(last, 1e-6f));
  // _viridis_data[128] is not a table entry here: interpolated, within 2/255.
  EXPECT_LT((viridis(128.0 / 255.0) - Eigen::Array3f(0.127568f, 0.566949f, 0.550556f)).abs().maxCoeff(), 2.0f / 255);
  const std::vector<double> values = {0.0, 3.0, 6.0, kInf, -1.0, kNaN};
  const ImageRGB map = heat_map(values, 3, 2, 3.0);
  EXPECT_EQ(map.at(0, 0).matrix(), viridis(0.0).matrix());
  EXPECT_EQ(map.at(1, 0).matrix(), last.matrix());
  EXPECT_EQ(map.at(2, 0).matrix(), viridis(1.0).matrix());  // above the maximum: saturated
  EXPECT_EQ(map.at(0, 1).matrix(), viridis(1.0).matrix());
  EXPECT_EQ(map.at(1, 1).matrix(), viridis(0.0).matrix());
  EXPECT_EQ(map.at(2, 1).matrix(), heat_map_no_data_colour().matrix());
  EXPECT_THROW(heat_map(values, 2, 2, 1.0), InvalidArgument);
  EXPECT_THROW(heat_map(values, 3, 2, 0.0), InvalidArgument);
  EXPECT_THROW(heat_map(values, 3, 2, kInf), InvalidArgument);
}

TEST(ReportHeatMap, ColourMapIsMonotonicInLightness) {
  // viridis is designed with lightness increasing from end to end.
  double previous = -1.0;
  for (int i = 0; i <= 100; ++i) {
    const Eigen::Array3f c = viridis(i / 100.0);
    Eigen::Vector3d linear;
    for (int k = 0; k < 3; ++k) linear[k] = srgb_decode(c[k]);
    const double L = XYZ_to_Lab(rgb_colour_space("srgb").RGB_to_XYZ * linear, xy_to_XYZ(D65_xy()))[0];
    EXPECT_GT(L, previous) << i;
    previous = L;
  }
}

TEST(ReportHeatMap, ColourBarKeepsTheMapAndShowsBothEnds) {
  std::vector<double> values(40 * 30);
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 5.0 * static_cast<double>(i % 40) / 39.0;
  const ImageRGB plain = heat_map(values, 40, 30, 5.0);
  const ImageRGB barred = heat_map_with_colour_bar(values, 40, 30, 5.0, "dE00");
  EXPECT_GT(barred.width(), 40 + 30);
  EXPECT_GE(barred.height(), 30);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 40; ++x) ASSERT_EQ(barred.at(x, y).matrix(), plain.at(x, y).matrix());
  bool has_top = false;
  bool has_bottom = false;
  bool has_ink = false;
  for (int y = 0; y < barred.height(); ++y)
    for (int x = 41; x < barred.width(); ++x) {
      const Eigen::Array3f c = barred.at(x, y);
      if (c.matrix() == viridis(1.0).matrix()) has_top = true;
      if (c.matrix() == viridis(0.0).matrix()) has_bottom = true;
      if (c.matrix() == Eigen::Array3f::Constant(0.1f).matrix()) has_ink = true;
    }
  EXPECT_TRUE(has_top);
  EXPECT_TRUE(has_bottom);
  EXPECT_TRUE(has_ink);  // tick labels and the label
  for (int y = 30; y < barred.height(); ++y) EXPECT_EQ(barred.at(0, y).matrix(), Eigen::Vector3f::Ones());
}

TEST(ReportHeatMap, ColourBarMakesRoomForItsLabel) {
  std::vector<double> values(40 * 30, 1.0);
  const std::string delta_E00 = "\xCE\x94" "E\xE2\x82\x80\xE2\x82\x80";  // ΔE₀₀
  const std::string long_label = delta_E00 + " (CIEDE2000) per pixel";
  const ImageRGB narrow = heat_map_with_colour_bar(values, 40, 30, 1.0, delta_E00);
  const ImageRGB wide = heat_map_with_colour_bar(values, 40, 30, 1.0, long_label);
  EXPECT_GT(wide.width(), narrow.width());
  // The label starts 10 px right of the map (gap at scale 1, 11 px text) and fits whole.
  EXPECT_GE(wide.width(), 40 + 10 + label_text().measure(long_label, 11).width);
  int ink_right = -1;
  for (int y = 0; y < 6 + label_text().line_height(11); ++y)
    for (int x = 41; x < wide.width(); ++x)
      if ((wide.at(x, y) != Eigen::Array3f::Ones()).any()) ink_right = std::max(ink_right, x);
  EXPECT_GT(ink_right, 40 + 10 + label_text().measure(delta_E00, 11).width);
  EXPECT_LT(ink_right, wide.width() - 1);
}

// ---- svg_plot ----

TEST(ReportSvg, XmlEscaping) {
  EXPECT_EQ(xml_escape("a<b & c>\"d\" 'e'"), "a&lt;b &amp; c&gt;&quot;d&quot; &#39;e&#39;");
  EXPECT_EQ(xml_problem("<a x=\"1\"><b/>t &amp; u</a>"), "");
  EXPECT_NE(xml_problem("<a><b></a>"), "");  // the checker itself notices errors
  EXPECT_NE(xml_problem("<a>x & y</a>"), "");
  EXPECT_NE(xml_problem("<a x=1></a>"), "");
}

TEST(ReportSvg, LinePlotIsWellFormedWithTheSeriesPoints) {
  SvgAxes axes;
  axes.title = "Error <ΔE00> & \"time\"";
  axes.x_label = "interval / nm";
  axes.y_label = "ΔE00";
  axes.x_range = SvgRange{0.0, 10.0};
  axes.y_range = SvgRange{0.0, 5.0};
  std::vector<SvgSeries> series = {{"mean", "", {0, 2.5, 5, 7.5, 10}, {0, 1, 2, 3, 5}},
                                   {"p95 <spectral>", "#ff0000", {1, 2, kNaN, 4, 5}, {1, 1, 1, 1, 1}}};
  const std::string svg = svg_line_plot(series, axes);
  EXPECT_EQ(xml_problem(svg), "") << svg;
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_EQ(svg.substr(svg.find_last_not_of('\n') - 5, 6), "</svg>");
  // The legend sits right of the plot, clear of the curves: the image is 640 wide plus its
  // column (48 + 7 px a character of the longest name, "p95 <spectral>").
  EXPECT_NE(svg.find("viewBox=\"0 0 786 400\""), std::string::npos);
  EXPECT_NE(svg.find("Error &lt;ΔE00&gt; &amp; &quot;time&quot;"), std::string::npos);
  EXPECT_NE(svg.find("p95 &lt;spectral&gt;"), std::string::npos);  // legend
  const std::size_t legend = svg.find("<g class=\"legend\">");
  ASSERT_NE(legend, std::string::npos);
  const std::size_t x1 = svg.find("x1=\"", legend) + 4;
  EXPECT_GT(std::stod(svg.substr(x1)), 640.0 - 24.0);  // beyond the plot's right edge (margin 24)
  EXPECT_NE(svg.find("stroke-dasharray=\"7 4\""), std::string::npos);  // the second series dashed
  const std::vector<std::string> lines = polyline_points(svg);
  ASSERT_EQ(lines.size(), 3u);  // the NaN splits the second series in two
  EXPECT_EQ(count_of(lines[0], ","), 5u);
  EXPECT_EQ(count_of(lines[1], ","), 2u);
  EXPECT_EQ(count_of(lines[2], ","), 2u);
  // Plot area 544 x 308 (640 - 72 - 24, 400 - 40 - 52): (0, 0) at the bottom left of it,
  // (10, 5) at the top right, (5, 2) in between.
  EXPECT_EQ(lines[0], "0.00,308.00 136.00,246.40 272.00,184.80 408.00,123.20 544.00,0.00");
  // Ticks with numeric labels: 0, 2, 4, ..., 10 on x.
  for (const char* tick : {">0<", ">2<", ">4<", ">6<", ">8<", ">10<"}) EXPECT_NE(svg.find(tick), std::string::npos);
}

TEST(ReportSvg, LogAxesAndAutoRanges) {
  SvgAxes axes;
  axes.log_y = true;
  axes.log_x = true;
  const std::string svg =
      svg_line_plot({{"error", "", {1, 5, 10, 20, -1}, {0.003, 0.02, 0.4, 2.0, 1.0}}}, axes);
  EXPECT_EQ(xml_problem(svg), "");
  for (const char* tick : {">0.001<", ">0.01<", ">0.1<", ">1<", ">10<", ">100<"})
    EXPECT_NE(svg.find(tick), std::string::npos) << tick;
  const auto lines = polyline_points(svg);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(count_of(lines[0], ","), 4u);  // x = -1 cannot be drawn on a log axis
  SvgAxes bad;
  bad.log_y = true;
  bad.y_range = SvgRange{0.0, 1.0};
  EXPECT_THROW(svg_line_plot({}, bad), InvalidArgument);
  EXPECT_THROW(svg_line_plot({{"a", "", {1, 2}, {1}}}, SvgAxes{}), InvalidArgument);
  EXPECT_EQ(xml_problem(svg_line_plot({}, SvgAxes{})), "");  // empty plots are still plots
}

TEST(ReportSvg, HistogramCountsBins) {
  const std::vector<double> values = {0.1, 0.2, 0.3, 1.1, 2.5, 2.6, 9.0, kNaN, -1.0};
  SvgPlotStyle style;
  style.title = "ΔE00 histogram";
  const std::string svg = svg_histogram(values, 3, 3.0, style);
  EXPECT_EQ(xml_problem(svg), "") << svg;
  // Bins [0, 1): 0.1 0.2 0.3 -1 -> 4; [1, 2): 1 ; [2, 3]: 2.5 2.6 9 -> 3.
  const auto bars = svg.find("<g fill=\"#3b528b\">");
  ASSERT_NE(bars, std::string::npos);
  EXPECT_EQ(count_of(svg.substr(bars, svg.find("</g>", bars) - bars), "<rect"), 3u);
  EXPECT_NE(svg.find("1 values &gt; 3"), std::string::npos);
  EXPECT_NE(svg.find("1 values &lt; 0"), std::string::npos);
  style.log_y = true;
  EXPECT_EQ(xml_problem(svg_histogram(values, 30, 3.0, style)), "");
  EXPECT_THROW(svg_histogram(values, 0, 3.0), InvalidArgument);
  EXPECT_THROW(svg_histogram(values, 3, kNaN), InvalidArgument);
}

TEST(ReportSvg, ScatterWithLabelsAndParetoFront) {
  SvgAxes axes;
  axes.title = "time vs error";
  axes.x_label = "time / ms";
  axes.y_label = "mean ΔE00";
  axes.log_x = true;
  axes.log_y = true;
  const std::vector<SvgPoint> points = {{1.0, 3.0, "RGB", ""},
                                        {10.0, 0.5, "spectral 10 nm", "#d62728"},
                                        {40.0, 0.1, "spectral 1 nm & more", ""},
                                        {20.0, 1.0, "dominated", ""},
                                        {kNaN, 1.0, "invisible", ""}};
  const std::string svg = svg_scatter_plot(points, axes, true);
  EXPECT_EQ(xml_problem(svg), "") << svg;
  EXPECT_EQ(count_of(svg, "<circle"), 4u);
  EXPECT_NE(svg.find("spectral 1 nm &amp; more"), std::string::npos);
  EXPECT_EQ(svg.find("invisible"), std::string::npos);
  const auto lines = polyline_points(svg);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(count_of(lines[0], ","), 3u);  // RGB, 10 nm, 1 nm; not the dominated point
}

// ---- base64 ----

TEST(ReportBase64, Rfc4648TestVectors) {
  // RFC 4648 sec. 10.
  EXPECT_EQ(base64_encode(std::string_view("")), "");
  EXPECT_EQ(base64_encode(std::string_view("f")), "Zg==");
  EXPECT_EQ(base64_encode(std::string_view("fo")), "Zm8=");
  EXPECT_EQ(base64_encode(std::string_view("foo")), "Zm9v");
  EXPECT_EQ(base64_encode(std::string_view("foob")), "Zm9vYg==");
  EXPECT_EQ(base64_encode(std::string_view("fooba")), "Zm9vYmE=");
  EXPECT_EQ(base64_encode(std::string_view("foobar")), "Zm9vYmFy");
  for (const char* text : {"", "f", "fo", "foo", "foob", "fooba", "foobar"}) {
    const std::vector<std::uint8_t> decoded = base64_decode(base64_encode(std::string_view(text)));
    EXPECT_EQ(std::string(decoded.begin(), decoded.end()), text);
  }
}

TEST(ReportBase64, AllBytesRoundTripAndBadInputThrows) {
  std::vector<std::uint8_t> bytes(256);
  for (int i = 0; i < 256; ++i) bytes[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(255 - i);
  const std::string text = base64_encode(std::span<const std::uint8_t>(bytes));
  EXPECT_EQ(text.size(), 344u);
  EXPECT_EQ(text.find_first_not_of("ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/="),
            std::string::npos);
  EXPECT_EQ(base64_decode(text), bytes);
  for (const char* bad : {"Zg=", "Z===", "Zg=a", "Zh==", "Zm9v!A==", "Zg==Zg==", " Zg="})
    EXPECT_THROW(base64_decode(bad), InvalidArgument) << bad;
}

// ---- png in memory ----

TEST(ReportPng, InMemoryEncodingEqualsTheFile) {
  std::vector<std::uint8_t> rgb(3 * 5 * 4);
  for (std::size_t i = 0; i < rgb.size(); ++i) rgb[i] = static_cast<std::uint8_t>(i * 7);
  const PngWriteOptions options{{{"Software", "specshade"}}, true};
  const std::vector<std::uint8_t> bytes = encode_png_rgb8(Image8(5, 4, rgb), options);
  const std::string path = temp_path("memory.png");
  write_png_rgb8(path, Image8(5, 4, rgb), options);
  EXPECT_EQ(file_bytes(path), bytes);
  const PngImage back = read_png_rgb8(path);
  fs::remove(path);
  EXPECT_EQ(back.image.bytes(), rgb);
  EXPECT_TRUE(back.has_srgb_chunk);
  EXPECT_THROW(encode_png_rgb8(Image8(5, 4, std::vector<std::uint8_t>(3))), InvalidArgument);
}

// ---- html_report ----

TEST(ReportHtml, SelfContainedWithEmbeddedPng) {
  ImageRGB image(4, 3, Eigen::Array3f(0.25f, 0.5f, 1.0f));
  image.at(0, 0) = Eigen::Array3f(1.5f, -0.5f, std::numeric_limits<float>::quiet_NaN());  // clamped, NaN -> 0
  const std::vector<std::uint8_t> png = display_image_png(image);
  HtmlReport report("Spectral vs RGB <test>");
  report.add_heading("Images & maps");
  report.add_paragraph("ΔE00 < 1 is \"just noticeable\"");
  report.add_image(image, "the image");
  report.add_svg(svg_line_plot({{"a", "", {0, 1}, {0, 1}}}, SvgAxes{}));
  report.add_table({"quantity", "value"}, {{"mean", "0.5"}, {"<max>", "2"}});
  report.add_side_by_side({report_image(image, "reference"), report_image(image, "RGB shortcut", 16)});
  const std::string html = report.html();
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("data:image/png;base64," + base64_encode(std::span<const std::uint8_t>(png))), std::string::npos);
  EXPECT_EQ(count_of(html, "data:image/png;base64,"), 3u);
  EXPECT_EQ(html.find("http"), std::string::npos);  // no URL at all: nothing to fetch
  EXPECT_EQ(html.find("<link"), std::string::npos);
  EXPECT_EQ(html.find(" src=\"/"), std::string::npos);
  EXPECT_NE(html.find("<title>Spectral vs RGB &lt;test&gt;</title>"), std::string::npos);
  EXPECT_NE(html.find("<h2>Images &amp; maps</h2>"), std::string::npos);
  EXPECT_NE(html.find("ΔE00 &lt; 1 is &quot;just noticeable&quot;"), std::string::npos);
  EXPECT_NE(html.find("<td>&lt;max&gt;</td>"), std::string::npos);
  EXPECT_NE(html.find("<figcaption>RGB shortcut</figcaption>"), std::string::npos);
  EXPECT_NE(html.find("width=\"16\" height=\"12\" class=\"pixelated\""), std::string::npos);
  EXPECT_NE(html.find("data-images-ok=\"pending\""), std::string::npos);
  EXPECT_NE(html.find("dataset.imagesOk"), std::string::npos);
  EXPECT_NE(html.find("<style>"), std::string::npos);

  // The embedded PNG decodes to the clamped display values.
  const std::string path = temp_path("embedded.png");
  {
    std::ofstream out(path, std::ios::binary);
    out.write(reinterpret_cast<const char*>(png.data()), static_cast<std::streamsize>(png.size()));
  }
  const PngImage back = read_png_rgb8(path);
  fs::remove(path);
  ASSERT_EQ(back.image.width(), 4);
  EXPECT_EQ(back.image.bytes()[0], 255);
  EXPECT_EQ(back.image.bytes()[1], 0);
  EXPECT_EQ(back.image.bytes()[2], 0);
  EXPECT_EQ(back.image.bytes()[3], 64);  // round(0.25 * 255)
  EXPECT_EQ(back.image.bytes()[4], 128);
  EXPECT_EQ(back.image.bytes()[5], 255);
  EXPECT_TRUE(back.has_srgb_chunk);
}

TEST(ReportHtml, RejectsBadInput) {
  HtmlReport report("x");
  EXPECT_THROW(report.add_heading("h", 0), InvalidArgument);
  EXPECT_THROW(report.add_heading("h", 7), InvalidArgument);
  EXPECT_THROW(report.add_image_png({1, 2, 3}, "not a png"), InvalidArgument);
  EXPECT_THROW(report.add_svg("<div></div>"), InvalidArgument);
  EXPECT_THROW(report.add_table({"a", "b"}, {{"1"}}), InvalidArgument);
  EXPECT_THROW(report.add_side_by_side({}), InvalidArgument);
  EXPECT_NO_THROW(report.add_table({}, {{"1"}, {"2", "3"}}));
}

TEST(ReportHtml, WriteIsAtomicAndComplete) {
  HtmlReport report("written");
  report.add_paragraph("hello");
  const std::string path = temp_path("written.html");
  report.write(path);
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  fs::remove(path);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), report.html());
  EXPECT_THROW(report.write(temp_path("no_such_dir/x.html")), Error);
}

// The sample report for tests/report_browser_test.sh: a synthetic "sphere" rendered in CIE RGB
// twice, the second with a channel-dependent error standing in for the RGB shortcut.
// SPECSHADE_SAMPLE_REPORT names the file (CTest sets it); otherwise a temporary file.
TEST(ReportHtml, WritesSampleReportForTheBrowserTest) {
  constexpr int kW = 160;
  constexpr int kH = 120;
  ImageRGB reference(kW, kH);
  ImageRGB shortcut(kW, kH);
  std::vector<std::uint8_t> mask(static_cast<std::size_t>(kW) * kH, 0);
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const double u = (x - kW / 2.0) / (kH * 0.42);
      const double v = (y - kH / 2.0) / (kH * 0.42);
      const double r2 = u * u + v * v;
      if (r2 >= 1.0) continue;
      mask[static_cast<std::size_t>(y) * kW + static_cast<std::size_t>(x)] = 1;
      const double n_dot_l = std::max(0.0, (-0.5 * u - 0.5 * v + 0.7 * std::sqrt(1.0 - r2)) / 0.995);
      const double highlight = std::pow(std::max(0.0, n_dot_l), 40.0);
      const Eigen::Array3d base(0.55, 0.25, 0.12);
      const Eigen::Array3d spectral = base * (0.05 + 0.9 * n_dot_l) + 0.6 * highlight;
      const Eigen::Array3d rgb = spectral * Eigen::Array3d(1.0 + 0.08 * n_dot_l, 0.96, 0.9 + 0.1 * u) +
                                 Eigen::Array3d(0.0, 0.0, 0.03 * highlight);
      reference.at(x, y) = spectral.cast<float>();
      shortcut.at(x, y) = rgb.cast<float>();
    }
  const DeltaEImage error = delta_E00_image(reference, shortcut, cie_rgb_display_white_XYZ());
  const ErrorStatistics stats = error_statistics(error.delta_E, mask);
  ASSERT_GT(stats.count, 1000u);
  ASSERT_GT(stats.max, 0.5);

  // CIE RGB -> sRGB display values (no adaptation; clipped), for viewing only.
  const Eigen::Matrix3d to_srgb = rgb_colour_space("srgb").XYZ_to_RGB * rgb_colour_space("cie-rgb").RGB_to_XYZ;
  const auto display = [&](const ImageRGB& cie) {
    ImageRGB out(cie.width(), cie.height());
    for (int y = 0; y < cie.height(); ++y)
      for (int x = 0; x < cie.width(); ++x) {
        const Eigen::Vector3d linear = to_srgb * cie.at(x, y).cast<double>().matrix();
        for (int c = 0; c < 3; ++c) out.at(x, y)[c] = static_cast<float>(srgb_encode(std::clamp(linear[c], 0.0, 1.0)));
      }
    return out;
  };
  const double max_dE = std::max(1.0, std::ceil(stats.max));
  std::vector<double> heat_values = error.delta_E;  // the background is "no data" (grey)
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] == 0) heat_values[i] = std::numeric_limits<double>::quiet_NaN();
  const ImageRGB heat = heat_map_with_colour_bar(heat_values, kW, kH, max_dE, "dE00");

  HtmlReport report("specshade sample report: spectral vs RGB");
  report.add_paragraph("A synthetic sphere rendered twice in CIE 1931 RGB; the second render stands in for the RGB "
                       "shortcut. Colour differences are CIEDE2000 relative to the display white E.");
  report.add_heading("Renders and colour difference");
  report.add_side_by_side({report_image(display(reference), "spectral reference", 2 * kW),
                           report_image(display(shortcut), "RGB shortcut", 2 * kW),
                           report_image(heat, "ΔE00 heat map", 2 * heat.width())});
  report.add_heading("Statistics over the covered pixels");
  const auto fixed = [](double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", v);
    return std::string(buffer);
  };
  report.add_table({"pixels", "mean", "median", "p95", "max", "share > 1", "share > 2"},
                   {{std::to_string(stats.count), fixed(stats.mean), fixed(stats.median), fixed(stats.p95),
                     fixed(stats.max), fixed(stats.share_above_1), fixed(stats.share_above_threshold)}});
  std::vector<double> covered;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i] != 0) covered.push_back(error.delta_E[i]);
  SvgPlotStyle hist;
  hist.title = "ΔE00 over the sphere";
  hist.x_label = "ΔE00";
  hist.y_label = "pixels";
  report.add_svg(svg_histogram(covered, 40, max_dE, hist));
  SvgAxes lines;
  lines.title = "Error against wavelength interval (illustrative)";
  lines.x_label = "interval / nm";
  lines.y_label = "ΔE00";
  lines.log_y = true;
  report.add_svg(svg_line_plot({{"mean", "", {1, 5, 10, 20}, {0.002, 0.01, 0.05, 0.4}},
                                {"p95", "", {1, 5, 10, 20}, {0.006, 0.04, 0.2, 1.3}}},
                               lines));
  SvgAxes pareto;
  pareto.title = "Run time against error (illustrative)";
  pareto.x_label = "time / ms";
  pareto.y_label = "mean ΔE00";
  pareto.log_x = true;
  pareto.log_y = true;
  report.add_svg(svg_scatter_plot({{2.0, stats.mean, "RGB shortcut", "#d62728"},
                                   {30.0, 0.05, "spectral 10 nm", ""},
                                   {60.0, 0.2, "spectral 20 nm, slow path", ""},
                                   {150.0, 0.01, "spectral 5 nm", ""},
                                   {700.0, 0.002, "spectral 1 nm", ""}},
                                  pareto, true));

  const char* env = std::getenv("SPECSHADE_SAMPLE_REPORT");
  const std::string path = env != nullptr && *env != '\0' ? std::string(env) : temp_path("sample_report.html");
  report.write(path);
  const std::vector<std::uint8_t> bytes = file_bytes(path);
  EXPECT_EQ(std::string(bytes.begin(), bytes.end()), report.html());
  EXPECT_EQ(report.html().find("http"), std::string::npos);
  if (env == nullptr || *env == '\0') fs::remove(path);
}

}  // namespace
}  // namespace specshade
