// report/svg_raster.hpp: the SVG subset of svg_plot.hpp drawn into pixels where the SVG puts
// them, and what it refuses.
#include <gtest/gtest.h>

#include <string>

#include "report/svg_plot.hpp"
#include "report/svg_raster.hpp"
#include "spectral/errors.hpp"

namespace specshade {
namespace {

bool near(const Eigen::Array3f& a, const Eigen::Array3f& b, float tolerance = 0.02f) {
  return (a - b).abs().maxCoeff() <= tolerance;
}

TEST(SvgRaster, ShapesLandOnTheirPixels) {
  const std::string svg =
      "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"100\" height=\"80\">"
      "<rect width=\"100\" height=\"80\" fill=\"#ffffff\"/>"
      "<rect x=\"10\" y=\"10\" width=\"20\" height=\"10\" fill=\"#ff0000\"/>"
      "<g stroke=\"#0000ff\" stroke-width=\"2\"><line x1=\"0\" y1=\"50\" x2=\"100\" y2=\"50\"/></g>"
      "<svg x=\"60\" y=\"0\" width=\"20\" height=\"20\" overflow=\"hidden\">"
      "<circle cx=\"10\" cy=\"10\" r=\"30\" fill=\"#00ff00\"><title>clipped</title></circle></svg>"
      "<polygon fill=\"#000\" points=\"40,60 60,60 60,80 40,80\"/>"
      "</svg>";
  const ImageRGB image = rasterise_svg_plot(svg);
  ASSERT_EQ(image.width(), 100);
  ASSERT_EQ(image.height(), 80);
  EXPECT_TRUE(near(image.at(20, 15), {1, 0, 0}));     // inside the red rectangle
  EXPECT_TRUE(near(image.at(5, 5), {1, 1, 1}));       // outside everything: white
  EXPECT_TRUE(near(image.at(50, 49), {0, 0, 1}));     // the 2 px line covers rows 49 and 50
  EXPECT_TRUE(near(image.at(50, 50), {0, 0, 1}));
  EXPECT_TRUE(near(image.at(50, 46), {1, 1, 1}));
  EXPECT_TRUE(near(image.at(70, 10), {0, 1, 0}));     // the circle inside its nested svg ...
  EXPECT_TRUE(near(image.at(85, 10), {1, 1, 1}));     // ... clipped to it
  EXPECT_TRUE(near(image.at(50, 70), {0, 0, 0}));     // the polygon
  // Twice the size: the same places twice as far.
  const ImageRGB twice = rasterise_svg_plot(svg, 2);
  EXPECT_EQ(twice.width(), 200);
  EXPECT_TRUE(near(twice.at(40, 30), {1, 0, 0}));
}

TEST(SvgRaster, DrawsALinePlotWithItsText) {
  SvgAxes axes;
  axes.title = "Title";
  axes.x_label = "wavelength (nm)";
  axes.y_label = "reflectance factor";
  const std::string svg = svg_line_plot({{"a", "#ff0000", {0.0, 1.0}, {0.0, 1.0}}}, axes);
  const ImageRGB image = rasterise_svg_plot(svg);
  // Dark text pixels in the title band (y < 32) and in the rotated y label's column (x < 24).
  int title_ink = 0, y_label_ink = 0, red = 0;
  for (int y = 0; y < image.height(); ++y)
    for (int x = 0; x < image.width(); ++x) {
      const auto p = image.at(x, y);
      if (p.maxCoeff() < 0.5f && y < 32) ++title_ink;
      if (p.maxCoeff() < 0.5f && x < 24) ++y_label_ink;
      if (p(0) > 0.8f && p(1) < 0.3f && p(2) < 0.3f) ++red;
    }
  EXPECT_GT(title_ink, 20);
  EXPECT_GT(y_label_ink, 50);
  EXPECT_GT(red, 300);  // the diagonal across the ~540 x 300 px plot area
}

TEST(SvgRaster, RefusesWhatSvgPlotDoesNotWrite) {
  EXPECT_THROW(rasterise_svg_plot("<g/>"), InvalidArgument);
  EXPECT_THROW(rasterise_svg_plot("<svg width=\"10\" height=\"10\"><path d=\"M0 0\"/></svg>"), InvalidArgument);
  EXPECT_THROW(rasterise_svg_plot("<svg width=\"10\" height=\"10\"><rect fill=\"hsl(0,0%,0%)\" width=\"1\" height=\"1\"/></svg>"),
               InvalidArgument);
  EXPECT_THROW(rasterise_svg_plot("<svg width=\"10\" height=\"10\"><text transform=\"scale(2)\">a</text></svg>"),
               InvalidArgument);
  EXPECT_THROW(rasterise_svg_plot("<svg width=\"10\" height=\"10\"></svg>", 5), InvalidArgument);
}

}  // namespace
}  // namespace specshade
