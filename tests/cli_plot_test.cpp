// `specshade plot` driven in-process: the SVG parses as XML, has a curve and a legend entry per
// sample and axis labels with units; the chromaticity diagrams put the spectral locus, the
// Planckian locus and the white point where the CIE's tables put them (the drawn pixel
// positions mapped back to chromaticity through the axes' tick labels).
#include <gtest/gtest.h>
#include <pugixml.hpp>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "file_contents.hpp"
#include "image/png_io.hpp"
#include "spectral/cmfs.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

using test_support::file_contents;
using test_support::run_cli;
using test_support::TemporaryDirectory;

struct Point {
  double x, y;
};

std::optional<double> as_number(const std::string& text) {
  if (text.empty()) return std::nullopt;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size()) return std::nullopt;
  return v;
}

// All elements named `name` under node, depth first.
std::vector<pugi::xml_node> all(pugi::xml_node node, const char* name) {
  std::vector<pugi::xml_node> out;
  for (const auto& x : node.select_nodes((std::string(".//") + name).c_str())) out.push_back(x.node());
  return out;
}

// One panel of a plot (an <svg> as svg_plot writes it): maps the data area's pixel
// coordinates back to data values by the tick labels (x: text-anchor middle under the plot at
// left + px; y: text-anchor end at top + py + 4).
class Panel {
 public:
  explicit Panel(pugi::xml_node svg) : svg_(svg) {
    for (pugi::xml_node child : svg.children("svg"))
      if (std::string(child.attribute("overflow").value()) == "hidden") data_ = child;
    EXPECT_TRUE(data_) << "no data area";
    const double left = data_.attribute("x").as_double(), top = data_.attribute("y").as_double();
    std::vector<Point> xs, ys;  // (value, local pixel)
    for (pugi::xml_node g : svg.children("g"))
      for (pugi::xml_node text : g.children("text")) {
        const auto v = as_number(text.text().get());
        if (!v) continue;
        const std::string anchor = text.attribute("text-anchor").value();
        if (anchor == "middle") xs.push_back({*v, text.attribute("x").as_double() - left});
        if (anchor == "end") ys.push_back({*v, text.attribute("y").as_double() - 4.0 - top});
      }
    EXPECT_GE(xs.size(), 2u);
    EXPECT_GE(ys.size(), 2u);
    if (xs.size() < 2 || ys.size() < 2) return;
    x_scale_ = (xs.back().x - xs.front().x) / (xs.back().y - xs.front().y);
    x_offset_ = xs.front().x - x_scale_ * xs.front().y;
    y_scale_ = (ys.back().x - ys.front().x) / (ys.back().y - ys.front().y);
    y_offset_ = ys.front().x - y_scale_ * ys.front().y;
  }
  pugi::xml_node data() const { return data_; }
  Point to_data(double px, double py) const { return {x_offset_ + x_scale_ * px, y_offset_ + y_scale_ * py}; }
  // Units per pixel on x and y: equal on an equal-aspect diagram.
  double x_scale() const { return x_scale_; }
  double y_scale() const { return y_scale_; }

  // Vertices of the polygon or polyline in the outline group titled title_prefix...
  std::vector<Point> outline(const std::string& title_prefix) const {
    std::vector<Point> points;
    for (pugi::xml_node g : data_.children("g")) {
      if (std::string(g.child_value("title")).rfind(title_prefix, 0) != 0) continue;
      for (pugi::xml_node shape : g.children()) {
        if (std::string(shape.name()) != "polygon" && std::string(shape.name()) != "polyline") continue;
        std::istringstream in(shape.attribute("points").value());
        std::string pair;
        while (in >> pair) {
          const auto comma = pair.find(',');
          points.push_back(to_data(std::stod(pair.substr(0, comma)), std::stod(pair.substr(comma + 1))));
        }
      }
    }
    return points;
  }
  // The data position of the dot whose <title> is `title`.
  std::optional<Point> dot(const std::string& title) const {
    for (pugi::xml_node circle : all(data_, "circle"))
      if (title == circle.child_value("title"))
        return to_data(circle.attribute("cx").as_double(), circle.attribute("cy").as_double());
    return std::nullopt;
  }
  std::string title() const {
    for (pugi::xml_node text : svg_.children("text"))
      if (std::string(text.attribute("font-weight").value()) == "bold") return text.text().get();
    return {};
  }

 private:
  pugi::xml_node svg_;
  pugi::xml_node data_;
  double x_scale_ = 1, x_offset_ = 0, y_scale_ = 1, y_offset_ = 0;
};

double distance_to(const std::vector<Point>& points, Point target) {
  double best = INFINITY;
  for (const Point& p : points) best = std::min(best, std::hypot(p.x - target.x, p.y - target.y));
  return best;
}

// The panels of an SVG file: the root itself, or the <svg> children svg_grid nested in it.
std::vector<pugi::xml_node> panels_of(const pugi::xml_document& doc) {
  pugi::xml_node root = doc.child("svg");
  std::vector<pugi::xml_node> panels;
  for (pugi::xml_node child : root.children("svg"))
    if (std::string(child.attribute("overflow").value()) != "hidden") panels.push_back(child);
  if (panels.empty()) panels.push_back(root);
  return panels;
}

std::optional<Panel> panel_titled(const pugi::xml_document& doc, const std::string& prefix) {
  for (pugi::xml_node p : panels_of(doc)) {
    Panel panel(p);
    if (panel.title().rfind(prefix, 0) == 0) return panel;
  }
  return std::nullopt;
}

// CIE 1931 2° chromaticity of a Planckian radiator computed here from Planck's law with the
// CIE's second radiation constant c2 = 1.4388e-2 m·K (CIE 015:2018 §9.5 / Appendix), summed
// over the 1 nm CMF table (the first radiation constant and Δλ cancel in xy).
Point planckian_xy(double temperature_K) {
  const auto& cmfs = cmfs_XYZ(Observer::CIE1931_2deg);
  double X = 0, Y = 0, Z = 0;
  for (std::size_t i = 0; i < cmfs.size(); ++i) {
    const double lambda_m = cmfs.wavelengths_nm()[i] * 1e-9;
    const double M = 1.0 / (std::pow(lambda_m, 5) * (std::exp(1.4388e-2 / (lambda_m * temperature_K)) - 1.0));
    X += M * cmfs.values()(static_cast<Eigen::Index>(i), 0);
    Y += M * cmfs.values()(static_cast<Eigen::Index>(i), 1);
    Z += M * cmfs.values()(static_cast<Eigen::Index>(i), 2);
  }
  return {X / (X + Y + Z), Y / (X + Y + Z)};
}

// CIE 1976 u'v' of xy (CIE 015:2018 §8.1), written out here.
Point uv_prime(Point xy) {
  const double d = -2.0 * xy.x + 12.0 * xy.y + 3.0;
  return {4.0 * xy.x / d, 9.0 * xy.y / d};
}

// Spectral chromaticity coordinates of the CIE 1931 2° standard observer at 520 nm and 700 nm,
// to four decimals as the CIE tabulates them (CIE 015:2018's table of the observer's
// chromaticity coordinates; the CIE's dataset "CIE 1931 2° chromaticity coordinates").
constexpr Point k520nm_xy{0.0743, 0.8338};
constexpr Point k700nm_xy{0.7347, 0.2653};
// D65, CIE 1931 2°: CIE 015:2018's chromaticities of the CIE illuminants (four decimals).
constexpr Point kD65_xy{0.3127, 0.3290};

TEST(CliPlot, SpectraSvgHasACurveAndALegendEntryPerSampleWithUnits) {
  TemporaryDirectory dir;
  const std::string svg = dir.file("cc.svg");
  const auto r = run_cli({"plot", "colorchecker", "-o", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.out, svg + "\n");
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description();
  Panel panel(doc.child("svg"));
  std::vector<std::string> series_titles;
  for (pugi::xml_node g : panel.data().children("g"))
    if (std::string(g.attribute("class").value()) == "series") {
      series_titles.push_back(g.child_value("title"));
      EXPECT_TRUE(g.child("polyline")) << g.child_value("title");
    }
  ASSERT_EQ(series_titles.size(), 24u);
  EXPECT_EQ(series_titles.front(), "dark_skin");
  EXPECT_EQ(series_titles.back(), "black_2");
  std::vector<std::string> legend;
  for (const pugi::xpath_node& text : doc.select_nodes("//g[@class='legend']/text")) legend.push_back(text.node().text().get());
  EXPECT_EQ(legend, series_titles);
  const std::string text = file_contents(svg);
  EXPECT_NE(text.find(">wavelength (nm)<"), std::string::npos);
  EXPECT_NE(text.find(">reflectance factor<"), std::string::npos);
  // The x axis spans the measured range, 380-730 nm for the BabelColor averages (the left
  // and right edges of the data area), not widened to round numbers.
  EXPECT_NEAR(panel.to_data(0, 0).x, 380.0, 0.05);  // coordinates are written to 0.01 px
  EXPECT_NEAR(panel.to_data(panel.data().attribute("width").as_double(), 0).x, 730.0, 0.05);  // coordinates are written to 0.01 px
}

TEST(CliPlot, LightSourcesArePlottedAsRelativeSpectralPower) {
  TemporaryDirectory dir;
  const std::string svg = dir.file("d65.svg");
  const auto r = run_cli({"plot", "--emissive", std::string(SPECSHADE_SOURCE_DIR) + "/data/illuminants/cie_d65.csv",
                          "-o", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = file_contents(svg);
  EXPECT_NE(text.find(">relative spectral power (peak = 1)<"), std::string::npos);
  EXPECT_EQ(text.find(">reflectance factor<"), std::string::npos);
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_string(text.c_str()));
  // Scaled to peak 1: the highest point of the curve is at y = 1.
  Panel panel(doc.child("svg"));
  double highest = -INFINITY;
  for (const auto& node : doc.select_nodes("//g[@class='series']/polyline")) {
    std::istringstream in(node.node().attribute("points").value());
    std::string pair;
    while (in >> pair) highest = std::max(highest, panel.to_data(0, std::stod(pair.substr(pair.find(',') + 1))).y);
  }
  EXPECT_NEAR(highest, 1.0, 1e-3);
}

TEST(CliPlotChromaticity, SpectralLocusPlanckianLocusAndWhiteAreWhereTheCIEPutsThem) {
  TemporaryDirectory dir;
  const std::string svg = dir.file("cc.svg");
  const auto r = run_cli({"plot", "colorchecker", "--chromaticity", "-o", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  pugi::xml_document doc;
  const pugi::xml_parse_result parsed = doc.load_file(svg.c_str());
  ASSERT_TRUE(parsed) << parsed.description();
  ASSERT_EQ(panels_of(doc).size(), 2u);  // spectra and xy
  const auto xy = panel_titled(doc, "CIE 1931 (x, y)");
  ASSERT_TRUE(xy);
  EXPECT_NEAR(xy->x_scale(), -xy->y_scale(), 1e-3 * xy->x_scale());  // equal aspect (y grows upwards)
  const std::vector<Point> locus = xy->outline("spectral locus");
  ASSERT_GT(locus.size(), 400u);  // 360-830 nm at 1 nm
  EXPECT_LT(distance_to(locus, k520nm_xy), 2e-4);
  EXPECT_LT(distance_to(locus, k700nm_xy), 2e-4);
  const auto white = xy->dot("D65 (white)");
  ASSERT_TRUE(white);
  EXPECT_NEAR(white->x, kD65_xy.x, 2e-4);
  EXPECT_NEAR(white->y, kD65_xy.y, 2e-4);
  // 6500 K: computed here from Planck; and near (0.3135, 0.3237), the value of
  // colour-science 0.4.6 (planck_law over the CIE 1931 2° CMFs, c2 = 1.4388e-2 m·K).
  const Point bb6500 = planckian_xy(6500.0);
  EXPECT_NEAR(bb6500.x, 0.3135, 2e-4);
  EXPECT_NEAR(bb6500.y, 0.3237, 2e-4);
  const auto mark = xy->dot("6500 K");
  ASSERT_TRUE(mark);
  EXPECT_NEAR(mark->x, bb6500.x, 1e-4);
  EXPECT_NEAR(mark->y, bb6500.y, 1e-4);
  EXPECT_LT(distance_to(xy->outline("Planckian locus"), bb6500), 1e-4);
  EXPECT_LT(distance_to(xy->outline("Planckian locus"), planckian_xy(2000.0)), 1e-4);
  // The samples: 24 patches, the six greys sharing one dot beside the white.
  const std::string text = file_contents(svg);
  EXPECT_NE(text.find("<title>dark_skin</title>"), std::string::npos);
  EXPECT_NE(text.find(" more</title>"), std::string::npos);
}

TEST(CliPlotChromaticity, UvDiagramAndBothPanels) {
  TemporaryDirectory dir;
  const std::string svg = dir.file("a.svg");
  const auto r = run_cli({"plot", "--emissive", std::string(SPECSHADE_SOURCE_DIR) + "/data/illuminants/cie_d65.csv",
                          "--chromaticity=both", "-o", svg});
  ASSERT_EQ(r.status, 0) << r.err;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(svg.c_str()));
  ASSERT_EQ(panels_of(doc).size(), 3u);
  const auto uv = panel_titled(doc, "CIE 1976 UCS (u′, v′)");
  ASSERT_TRUE(uv);
  EXPECT_LT(distance_to(uv->outline("spectral locus"), uv_prime(k520nm_xy)), 2e-4);
  EXPECT_LT(distance_to(uv->outline("spectral locus"), uv_prime(k700nm_xy)), 2e-4);
  // The light's own chromaticity (no white point for lights).
  const auto d65 = uv->dot("cie_d65:D65");
  const auto d65_plain = uv->dot("D65");
  ASSERT_TRUE(d65 || d65_plain) << file_contents(svg);
  const Point p = d65 ? *d65 : *d65_plain;
  EXPECT_NEAR(p.x, uv_prime(kD65_xy).x, 2e-4);
  EXPECT_NEAR(p.y, uv_prime(kD65_xy).y, 2e-4);
  EXPECT_EQ(file_contents(svg).find("(white)"), std::string::npos);
  const auto xy = panel_titled(doc, "CIE 1931 (x, y)");
  ASSERT_TRUE(xy);
}

TEST(CliPlot, HtmlHasThePanelsAndATableOfChromaticities) {
  TemporaryDirectory dir;
  const std::string html = dir.file("cc.html");
  const auto r = run_cli({"plot", "colorchecker", "--chromaticity=uv", "--illuminant", "D50", "-o", html});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = file_contents(html);
  std::size_t svgs = 0;
  for (std::size_t at = text.find("<svg"); at != std::string::npos; at = text.find("<svg", at + 1)) ++svgs;
  EXPECT_GE(svgs, 2u);  // spectra, u'v' (each with its nested data area)
  EXPECT_NE(text.find("CIE 1976 UCS"), std::string::npos);
  EXPECT_EQ(text.find("CIE 1931 (x, y) chromaticity"), std::string::npos);
  EXPECT_NE(text.find("<th>u′</th>"), std::string::npos);
  EXPECT_NE(text.find("<td>dark_skin</td>"), std::string::npos);
  // D50's white, CIE 015:2018's chromaticities of the CIE illuminants: (0.3457, 0.3585).
  EXPECT_NE(text.find("<td>D50 (white)</td><td>0.3457</td><td>0.3585</td>"), std::string::npos);
}

// ArgyllCMS .sp files (CGATS): each a light, named by its file in the legend and the table.
TEST(CliPlot, ArgyllSpectraOfLightsWithTheirChromaticities) {
  TemporaryDirectory dir;
  const std::string html = dir.file("lights.html");
  const std::string data = std::string(SPECSHADE_TEST_DIR) + "/data/cgats/";
  const auto r = run_cli({"plot", "--emissive", "--chromaticity", data + "argyll_d50.sp",
                          data + "argyll_spotread_hires.sp", "-o", html});
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string text = file_contents(html);
  EXPECT_NE(text.find("<title>argyll_d50.sp</title>"), std::string::npos);  // no directory in the name
  EXPECT_EQ(text.find("<title>" + data), std::string::npos);
  EXPECT_NE(text.find(">relative spectral power (peak = 1)<"), std::string::npos);
  // Argyll's D50 table is CIE D50: (0.3457, 0.3585), CIE 015:2018's chromaticities of the CIE
  // illuminants; CCT about 5003 K (CIE 015:2018 for D50), here 5002 K from the tabulated SPD.
  EXPECT_NE(text.find("<td>argyll_d50.sp</td><td>0.3457</td><td>0.3585</td>"), std::string::npos);
  EXPECT_NE(text.find("<th>CCT (K)</th>"), std::string::npos);
  EXPECT_EQ(text.find("(white)"), std::string::npos);  // lights: no adopted white
}

// The PNG is the SVG rasterised at twice its size: same layout, the white point's dot black.
TEST(CliPlot, PngIsTheSvgAtTwiceItsSize) {
  TemporaryDirectory dir;
  const std::string svg = dir.file("cc.svg"), png = dir.file("cc.png");
  ASSERT_EQ(run_cli({"plot", "colorchecker", "--chromaticity", "-o", svg}).status, 0);
  const auto r = run_cli({"plot", "colorchecker", "--chromaticity", "-o", png});
  ASSERT_EQ(r.status, 0) << r.err;
  pugi::xml_document doc;
  ASSERT_TRUE(doc.load_file(svg.c_str()));
  const PngImage image = read_png_rgb8(png);
  EXPECT_TRUE(image.has_srgb_chunk);
  EXPECT_EQ(image.image.width(), 2 * doc.child("svg").attribute("width").as_int());
  EXPECT_EQ(image.image.height(), 2 * doc.child("svg").attribute("height").as_int());
  // The D65 dot (black, r = 4): its centre, in the panel's and the data area's offsets, x 2.
  pugi::xml_node panel;
  for (pugi::xml_node p : doc.child("svg").children("svg"))
    if (Panel(p).title().rfind("CIE 1931", 0) == 0) panel = p;
  ASSERT_TRUE(panel);
  const pugi::xml_node data = Panel(panel).data();
  pugi::xml_node dot;
  for (pugi::xml_node circle : all(data, "circle"))
    if (std::string(circle.child_value("title")) == "D65 (white)") dot = circle;
  ASSERT_TRUE(dot);
  const int x = static_cast<int>(2 * (panel.attribute("x").as_double() + data.attribute("x").as_double() +
                                      dot.attribute("cx").as_double()));
  const int y = static_cast<int>(2 * (panel.attribute("y").as_double() + data.attribute("y").as_double() +
                                      dot.attribute("cy").as_double()));
  const std::uint8_t* pixel = image.image.data() + 3 * (static_cast<std::size_t>(y) * image.image.width() + x);
  EXPECT_LT(pixel[0] + pixel[1] + pixel[2], 60) << int(pixel[0]) << " " << int(pixel[1]) << " " << int(pixel[2]);
  const std::uint8_t* corner = image.image.data();
  EXPECT_EQ(corner[0] + corner[1] + corner[2], 3 * 255);  // the white background
}

TEST(CliPlot, RefusesOtherNamesAndIlluminantsForLights) {
  TemporaryDirectory dir;
  auto r = run_cli({"plot", "colorchecker", "-o", dir.file("x.pdf")});
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("expected OUT.svg, OUT.png or OUT.html"), std::string::npos) << r.err;
  r = run_cli({"plot", "colorchecker", "--chromaticity=lab", "-o", dir.file("x.svg")});
  EXPECT_EQ(r.status, 2);
  r = run_cli({"plot", "colorchecker", "--chromaticity", "uv", "-o", dir.file("x.svg")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("write --chromaticity=uv"), std::string::npos) << r.err;
  r = run_cli({"plot", "--emissive", "--illuminant", "A", "colorchecker", "-o", dir.file("x.svg")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("--illuminant applies to reflectances"), std::string::npos) << r.err;
  r = run_cli({"plot", "no-such-file.csv", "-o", dir.file("x.svg")});
  EXPECT_EQ(r.status, 1);
  EXPECT_FALSE(std::filesystem::exists(dir.file("x.svg")));
  r = run_cli({"plot", "colorchecker", "-o", dir.file("missing/x.svg")});
  EXPECT_EQ(r.status, 1);
}

}  // namespace
}  // namespace specshade::cli
