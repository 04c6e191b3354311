// Reflectances outside [0, 1] warn and are used as given: in `specshade colour` (samples read
// as reflectances, not with --emissive) and in scene materials, through render and compare.
// The warning names the file (the scene's line for a material) and the extreme value; the
// exit status stays 0.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.hpp"
#include "shading/scene/scene_json.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

namespace fs = std::filesystem;
using test_support::run_cli;

class CliReflectanceWarning : public ::testing::Test {
 protected:
  void SetUp() override {
    // Column a in percent (the usual mistake), b a fluorescent sample a little above 1, c
    // with noise below 0.
    std::ofstream(path("paints.csv")) << "wavelength_nm,a,b,c\n380,40,0.5,-0.003\n580,93.3,1.08,0.2\n780,60,0.7,0.3\n";
  }
  std::string path(const std::string& name) const { return dir_.file(name); }

  // A 16 x 10 scene whose one object has `material` (on line 5) and the background `background`
  // (line 3).
  std::string scene(const std::string& material, const std::string& background = R"({"constant": 0})") const {
    std::ofstream(path("scene.json")) << "{\n  \"image\": {\"width\": 16, \"height\": 10},\n  \"background\": "
                                      << background << ",\n  \"lights\": [{}],\n  \"objects\": [{\"material\": "
                                      << material << ",\n    \"shape\": {\"sphere\": {}}, \"model\": {\"type\": \"phong\"}}]\n}\n";
    return path("scene.json");
  }
  test_support::TemporaryDirectory dir_;
};

TEST_F(CliReflectanceWarning, ColourWarnsAndContinues) {
  // Column a up to 93.3 makes the file look like percent: divided by 100, with a note; what
  // is still outside [0, 1] then warns.
  const auto r = run_cli({"colour", path("paints.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(std::count(r.out.begin(), r.out.end(), '\n') - std::count(r.out.begin(), r.out.end(), '#'), 4);  // header + 3
  EXPECT_NE(r.err.find("specshade: note: " + path("paints.csv") +
                       ": reflectances up to 93.3 read as percent and divided by 100 (--scale 1 to use them as they are)"),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("specshade: warning: " + path("paints.csv") +
                       ": values below 0 (min -3e-05 in column 'c' at 380 nm; 1 of 3 columns)"),
            std::string::npos)
      << r.err;
  // --scale 1: as given, and warned about.
  const auto as_given = run_cli({"colour", "--scale", "1", path("paints.csv")});
  ASSERT_EQ(as_given.status, 0) << as_given.err;
  EXPECT_NE(as_given.err.find("specshade: warning: " + path("paints.csv") +
                              ": values above 1 (max 93.3 in column 'a' at 580 nm; 2 of 3 columns); "
                              "values below 0 (min -0.003 in column 'c' at 380 nm; 1 of 3 columns)"),
            std::string::npos)
      << as_given.err;
  EXPECT_NE(as_given.err.find("read as reflectances (use --emissive for light sources), used as given"), std::string::npos);
  // The same with -o: the file is written.
  ASSERT_EQ(run_cli({"colour", path("paints.csv"), "-o", path("out.csv")}).status, 0);
  EXPECT_TRUE(fs::exists(path("out.csv")));
}

TEST_F(CliReflectanceWarning, NoWarningForLightSourcesOrTheBuiltInSets) {
  const auto emissive = run_cli({"colour", "--emissive", path("paints.csv")});
  EXPECT_EQ(emissive.status, 0);
  EXPECT_EQ(emissive.err.find("warning"), std::string::npos) << emissive.err;  // notes only (the range's extension)
  const auto builtin = run_cli({"colour", "colorchecker", "cri-tcs", "colorchecker-ohta"});
  EXPECT_EQ(builtin.status, 0);
  EXPECT_EQ(builtin.err.find("warning"), std::string::npos) << builtin.err;
}

TEST_F(CliReflectanceWarning, SceneMaterialsWarnWithTheirLine) {
  const std::string file = path("scene.json");
  const Scene s = read_scene_file(scene(R"({"file": "paints.csv", "column": "a"})", R"({"dataset": "illuminants/cie_d65.csv"})"));
  ASSERT_EQ(s.warnings.size(), 2u);
  EXPECT_EQ(s.warnings[0].rfind(file + ":3: background: the reflectance dataset illuminants/cie_d65.csv:", 0), 0u)
      << s.warnings[0];
  EXPECT_NE(s.warnings[0].find("has values above 1 (max 117.8 at 460 nm); it is used as given"), std::string::npos)
      << s.warnings[0];
  EXPECT_EQ(s.warnings[1], file + ":5: objects[0].material: the reflectance file " + path("paints.csv") +
                               ":a has values above 1 (max 93.3 at 580 nm); it is used as given");
  // Inside [0, 1] (or a constant, or a metal): no warning.
  EXPECT_TRUE(read_scene_file(scene(R"({"dataset": "colorchecker", "column": "red"})")).warnings.empty());
  EXPECT_TRUE(read_scene_file(scene(R"({"metal": "Au"})")).warnings.empty());
  // Noise below 0 is reported the same way.
  const Scene noisy = read_scene_file(scene(R"({"file": "paints.csv", "column": "c"})"));
  ASSERT_EQ(noisy.warnings.size(), 1u);
  EXPECT_NE(noisy.warnings[0].find("values below 0 (min -0.003 at 380 nm)"), std::string::npos) << noisy.warnings[0];
}

TEST_F(CliReflectanceWarning, RenderAndCompareWarnAndWrite) {
  const std::string file = scene(R"({"file": "paints.csv", "column": "b"})");
  const std::string expected = "specshade: warning: " + file + ":5: objects[0].material: the reflectance file " +
                               path("paints.csv") + ":b has values above 1 (max 1.08 at 580 nm); it is used as given\n";
  const auto render = run_cli({"render", file, "-o", path("out.exr")});
  ASSERT_EQ(render.status, 0) << render.err;
  EXPECT_EQ(render.err.rfind(expected, 0), 0u) << render.err;
  EXPECT_TRUE(fs::exists(path("out.exr")));
  const auto compare = run_cli({"compare", file, "--report", path("report")});
  ASSERT_EQ(compare.status, 0) << compare.err;
  EXPECT_EQ(compare.err.rfind(expected, 0), 0u) << compare.err;
  EXPECT_TRUE(fs::exists(path("report/index.html")));
}

}  // namespace
}  // namespace specshade
