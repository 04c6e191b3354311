#include "spectral/enum_names.hpp"

#include <gtest/gtest.h>

#include "image/display.hpp"
#include "shading/models/fresnel.hpp"
#include "shading/render/renderer.hpp"
#include "spectral/cmfs.hpp"
#include "spectral/interpolation.hpp"
#include "spectral/tristimulus.hpp"

namespace specshade {
namespace {

enum class Shape { Circle, Square, Triangle };

constexpr std::array kShapeNames{EnumName<Shape>{Shape::Circle, "circle"}, EnumName<Shape>{Shape::Circle, "round"},
                                 EnumName<Shape>{Shape::Square, "square"}, EnumName<Shape>{Shape::Triangle, "triangle"}};

TEST(EnumNames, AliasesParseAndTheFirstEntryIsTheName) {
  EXPECT_EQ(parse_enum("round", kShapeNames, "shape"), Shape::Circle);
  EXPECT_EQ(parse_enum("triangle", kShapeNames, "shape"), Shape::Triangle);
  EXPECT_EQ(enum_name(Shape::Circle, kShapeNames), "circle");
  EXPECT_EQ(enum_name_list(kShapeNames), "circle, square or triangle");
}

TEST(EnumNames, UnknownNameListsTheCanonicalNames) {
  EXPECT_EQ(parse_enum("Circle", kShapeNames, "shape"), Shape::Circle);  // names are read in any case
  try {
    parse_enum("hexagon", kShapeNames, "shape");
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "unknown shape 'hexagon' (expected circle, square or triangle)");
  }
  try {
    parse_enum("sqare", kShapeNames, "shape");  // one edit from a name: named
    FAIL() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "unknown shape 'sqare' (did you mean 'square'?) (expected circle, square or triangle)");
  }
  EXPECT_THROW(enum_name(static_cast<Shape>(7), kShapeNames), InvalidArgument);
}

// Every enum the program reads round-trips through its name.
TEST(EnumNames, ProgramEnumsRoundTrip) {
  for (const RenderPath& v : {RenderPath{SpectralPath{}}, RenderPath{RGBPath{}}, RenderPath{ExactPath{}}})
    EXPECT_EQ(parse_evaluation_path(to_string(v)).index(), v.index());
  for (auto v : {RGBLights::Actual, RGBLights::Main, RGBLights::White}) EXPECT_EQ(parse_rgb_lights(to_string(v)), v);
  for (auto v : {FresnelModel::NormalIncidence, FresnelModel::CookTorranceFromR, FresnelModel::ExactConductor,
                 FresnelModel::Schlick})
    EXPECT_EQ(parse_fresnel_model(to_string(v)), v);
  for (auto v : {DisplayMode::Paper, DisplayMode::Colorimetric}) EXPECT_EQ(parse_display_mode(to_string(v)), v);
  for (auto v : {Interpolation::Auto, Interpolation::Sprague, Interpolation::CubicSpline, Interpolation::Linear})
    EXPECT_EQ(parse_interpolation(to_string(v)), v);
  for (auto v : {Extrapolation::Constant, Extrapolation::Zero}) EXPECT_EQ(parse_extrapolation(to_string(v)), v);
  for (auto v : {Observer::CIE1931_2deg, Observer::CIE1964_10deg}) EXPECT_EQ(parse_observer(to_string(v)), v);
  for (auto v : {TristimulusMethod::Integration, TristimulusMethod::ASTME308})
    EXPECT_EQ(parse_tristimulus_method(to_string(v)), v);
  EXPECT_EQ(parse_observer("10"), Observer::CIE1964_10deg);
  EXPECT_EQ(parse_interpolation("spline"), Interpolation::CubicSpline);
  EXPECT_EQ(to_string(Interpolation::CubicSpline), "cubic-spline");
}

}  // namespace
}  // namespace specshade
