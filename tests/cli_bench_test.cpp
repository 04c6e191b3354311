// `specshade bench` and the render options of the exact path (`--path exact|auto`, `--explain`)
// in-process, on small images: the JSON tables, the picks, the report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <sstream>

#include "analysis/scene_methods.hpp"
#include "cli/run.hpp"
#include "spectral/errors.hpp"
#include "image/exr_io.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

int run_bench_cli(std::vector<std::string> args, std::string* out_text, std::string* err_text) {
  args.insert(args.begin(), "specshade");
  std::vector<const char*> argv;
  for (const auto& a : args) argv.push_back(a.c_str());
  std::ostringstream out, err;
  const int status = run(static_cast<int>(argv.size()), argv.data(), out, err);
  *out_text = out.str();
  *err_text = err.str();
  return status;
}

std::string scene_path(const char* name) {
  return (std::filesystem::path(SPECSHADE_SOURCE_DIR) / "data" / "scenes" / name).string();
}

class CliBench : public ::testing::Test {
 protected:
  std::string path(const std::string& name) const { return dir_.file(name); }
  test_support::TemporaryDirectory dir_;
};

// --quick: one repeat and small renders unless given, progress on stderr for every item.
TEST_F(CliBench, QuickRunReportsProgress) {
  std::string out, err;
  ASSERT_EQ(run_bench_cli({"bench", "--quick", "--sections", "scenes,figures", "--scene",
                           scene_path("paper_colours_under_A.json"), "--json", path("quick.json")},
                          &out, &err),
            0)
      << err;
  EXPECT_NE(err.find("scene " + scene_path("paper_colours_under_A.json") + " (1 of 1, at "), std::string::npos) << err;
  EXPECT_NE(err.find("fig05 (1 of 9, at "), std::string::npos) << err;
  EXPECT_NE(err.find("fig13 (9 of 9, at "), std::string::npos) << err;
  EXPECT_NE(out.find("(96 x 60)"), std::string::npos) << out;  // --quick's scene size
  EXPECT_NE(out.find("all tiles, 48 px"), std::string::npos) << out;
  // The defaults are in --help.
  ASSERT_EQ(run_bench_cli({"bench", "--help"}, &out, &err), 0);
  for (const char* shown : {"--repeats", "=5", "--figure-tile", "=160", "--quick"})
    EXPECT_NE(out.find(shown), std::string::npos) << shown << "\n" << out;
}

// --sections scaling: the three paths on the conductor scene with 1, 2, 4, 8 lights on 1 and on
// --threads threads, then at four sizes; set-up, CPU time and the exact/RGB ratios beside;
// two plots in the report.
TEST_F(CliBench, ScalingWithLightsAndImageSize) {
  std::string out, err;
  ASSERT_EQ(run_bench_cli({"bench", "--sections", "scaling", "--width", "32", "--height", "20", "--repeats", "1",
                           "--min-round-time", "0", "--threads", "2", "--json", path("scaling.json"), "--report",
                           path("scaling_report")},
                          &out, &err),
            0)
      << err;
  std::ifstream in(path("scaling.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["scaling"].size(), 36u);  // 3 paths × 4 light counts × 2 thread counts, then 3 × 4 sizes
  EXPECT_EQ(j["settings"]["min_round_seconds"].get<double>(), 0.0);
  EXPECT_EQ(j["settings"]["repeats"].get<int>(), 1);
  EXPECT_EQ(j["settings"]["threads"].get<int>(), 2);
  const std::vector<std::size_t> lights{1, 1, 1, 2, 2, 2, 4, 4, 4, 8, 8, 8};
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(j["scaling"][i]["lights"].get<std::size_t>(), lights[i % 12]) << i;
    EXPECT_EQ(j["scaling"][i]["threads"].get<int>(), i < 12 ? 1 : 2) << i;
  }
  EXPECT_EQ(j["scaling"][24]["width"].get<int>(), 8);   // a quarter of 32
  EXPECT_EQ(j["scaling"][33]["width"].get<int>(), 64);  // twice
  for (const auto& r : j["scaling"]) {
    EXPECT_GT(r["ns_per_pixel"].get<double>(), 0.0) << r;
    EXPECT_GT(r["cpu_ns_per_pixel"].get<double>(), 0.0) << r;
    EXPECT_GT(r["setup_ms"].get<double>(), 0.0) << r;
    EXPECT_GT(r["exact_over_rgb_cpu"]["median"].get<double>(), 0.0) << r;
  }
  // The ratio of a scene is the one of its exact row over its RGB row within the round (1 round).
  const auto& rgb = j["scaling"][0];
  const auto& exact = j["scaling"][1];
  EXPECT_EQ(exact["path"], "exact");
  EXPECT_NEAR(exact["exact_over_rgb"]["median"].get<double>(),
              exact["ns_per_pixel"].get<double>() / rgb["ns_per_pixel"].get<double>(), 1e-9);
  std::ifstream report(path("scaling_report/index.html"));
  const std::string html((std::istreambuf_iterator<char>(report)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("against the number of lights"), std::string::npos);
  EXPECT_NE(html.find("against the image size"), std::string::npos);
  EXPECT_THROW(conductor_scene(9, 8, 8), InvalidArgument);
}

TEST_F(CliBench, ScenesAndFiguresTablesWithPicks) {
  std::string out, err;
  ASSERT_EQ(run_bench_cli({"bench", "--sections", "scenes,figures", "--scene", scene_path("paper_metals_under_D65_and_A.json"),
                           "--width", "48", "--height", "30", "--figure-tile", "16", "--repeats", "1",
                           "--min-round-time", "0", "--tolerance",
                           "0.001", "--tolerance", "0.1", "--json", path("bench.json"), "--report", path("report")},
                          &out, &err),
            0)
      << err;
  std::ifstream in(path("bench.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["tables"].size(), 1u);
  const auto& rows = j["tables"][0]["rows"];
  EXPECT_EQ(rows.size(), 24u);  // 2 RGB, 4 brute force, 2 E2022, 6 Gauss, 4 hero, 5 Peercy, exact
  bool exact_found = false;
  for (const auto& r : rows) {
    EXPECT_GT(r["ns_per_item"].get<double>(), 0.0) << r["method"];
    // The spread of the runs brackets the median.
    EXPECT_LE(r["ns_per_item_min"].get<double>(), r["ns_per_item"].get<double>()) << r["method"];
    EXPECT_GE(r["ns_per_item_max"].get<double>(), r["ns_per_item"].get<double>()) << r["method"];
    if (r["method"] == "brute force 1 nm") {
      EXPECT_EQ(r["dE00_max"].get<double>(), 0.0);
    }
    if (r["method"] == "exact path") {
      exact_found = true;
      EXPECT_LE(r["dE00_max"].get<double>(), 1e-3);
    }
  }
  EXPECT_TRUE(exact_found);
  // The shading threads' CPU time against wall time × threads: a share of the cores.
  const double share = j["tables"][0]["cores_share"].get<double>();
  EXPECT_GT(share, 0.0);
  EXPECT_LE(share, 1.05);
  EXPECT_NE(out.find("shading threads on a core"), std::string::npos) << out;
  // Ranked on the CPU times exactly when the threads were off their cores for a tenth of the
  // wall time or more (other processes, or renders as small as these, where starting the
  // threads counts).
  EXPECT_EQ(j["tables"][0]["picks_by"].get<std::string>(), share < 0.9 ? "cpu_time" : "wall_time");
  EXPECT_EQ(out.find("fastest by CPU time") != std::string::npos, share < 0.9);
  // The pick for 1e-3 meets it and no row meeting it is faster.
  const auto& pick = j["tables"][0]["picks"][0];
  EXPECT_EQ(pick["tolerance"].get<double>(), 1e-3);
  ASSERT_TRUE(pick["method"].is_string());
  const std::string ranked_on = share < 0.9 ? "cpu_ns_per_item" : "ns_per_item";
  double pick_ns = 0;
  for (const auto& r : rows)
    if (r["method"] == pick["method"]) pick_ns = r[ranked_on].get<double>();
  for (const auto& r : rows)
    if (r["dE00_max"].get<double>() <= 1e-3) {
      EXPECT_GE(r[ranked_on].get<double>(), pick_ns) << r["method"];
    }
  // Ties: every row named is another one meeting the tolerance.
  ASSERT_TRUE(pick["tied_with"].is_array());
  for (const auto& name : pick["tied_with"]) {
    EXPECT_NE(name, pick["method"]);
    for (const auto& r : rows)
      if (r["method"] == name) {
        EXPECT_LE(r["dE00_max"].get<double>(), 1e-3) << name;
      }
  }
  EXPECT_EQ(j["figures"].size(), 9u);
  for (const auto& f : j["figures"]) {
    EXPECT_LE(f["exact_dE00_max"].get<double>(), 1e-3) << f["figure"];
    const auto& round = f["exact_over_rgb_per_round"];
    EXPECT_LE(round["min"].get<double>(), round["max"].get<double>()) << f["figure"];
    EXPECT_GT(round["min"].get<double>(), 0.0) << f["figure"];
  }
  EXPECT_TRUE(std::filesystem::exists(path("report/index.html")));
  EXPECT_NE(out.find(share < 0.9 ? "fastest by CPU time meeting max ΔE00" : "fastest meeting max ΔE00"), std::string::npos);
}

TEST_F(CliBench, BatchSectionReportsTheRatioToThePlainProduct) {
  std::string out, err;
  ASSERT_EQ(run_bench_cli({"bench", "--quick", "--sections", "batch", "--json", path("batch.json")}, &out, &err), 0) << err;
  EXPECT_NE(out.find("median of 3,"), std::string::npos) << out;
  std::ifstream in(path("batch.json"));
  const nlohmann::json j = nlohmann::json::parse(in);
  ASSERT_EQ(j["batch"].size(), 4u);
  for (const auto& r : j["batch"]) EXPECT_GT(r["ratio_to_plain_product"].get<double>(), 0.0);
}

TEST_F(CliBench, BadSceneFailsBeforeTimingAndWritesNothing) {
  std::string out, err;
  EXPECT_EQ(run_bench_cli({"bench", "--scene", path("missing.json"), "--json", path("x.json")}, &out, &err), 1);
  EXPECT_NE(err.find("missing.json"), std::string::npos) << err;
  EXPECT_FALSE(std::filesystem::exists(path("x.json")));
  EXPECT_EQ(run_bench_cli({"bench", "--sections", "batch", "--json", path("no/such/dir/x.json")}, &out, &err), 1);
  EXPECT_NE(err.find("--json"), std::string::npos) << err;
  EXPECT_EQ(out.find("Batch"), std::string::npos);  // failed before anything was timed
  EXPECT_EQ(run_bench_cli({"bench", "--sections", "nonsense"}, &out, &err), 2);
  EXPECT_EQ(run_bench_cli({"bench", "--repeats", "0"}, &out, &err), 2);
  EXPECT_EQ(run_bench_cli({"bench", "--min-round-time", "-1"}, &out, &err), 2);
}

TEST_F(CliBench, RenderExactAutoAndExplain) {
  std::string out, err;
  ASSERT_EQ(run_bench_cli({"render", scene_path("paper_translucency_under_F11.json"), "--path", "auto", "--explain", "-o",
                           path("a.exr")},
                          &out, &err),
            0)
      << err;
  EXPECT_NE(err.find("--path auto chose exact"), std::string::npos) << err;
  EXPECT_NE(err.find("products of spectra integrated once"), std::string::npos) << err;
  EXPECT_NE(err.find("T(translucent cyan filter)"), std::string::npos) << err;
  EXPECT_EQ(read_exr_rgb(path("a.exr")).image.width(), 512);
  ASSERT_EQ(run_bench_cli({"render", scene_path("paper_colours_under_A.json"), "--path", "auto", "-o", path("b.exr")}, &out,
                          &err),
            0);
  EXPECT_NE(err.find("--path auto chose rgb"), std::string::npos) << err;
  EXPECT_EQ(run_bench_cli({"render", scene_path("paper_colours_under_A.json"), "--path", "exact", "--tolerance", "0", "-o",
                           path("c.exr")},
                          &out, &err),
            2);
  EXPECT_FALSE(std::filesystem::exists(path("c.exr")));
}

}  // namespace
}  // namespace specshade::cli
