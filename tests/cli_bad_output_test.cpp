// Every command with bad output paths and absurd sizes: a missing directory, a directory that
// is not writable, a file where a directory is expected, sizes out of range. Each must exit
// non-zero with a message naming the option or path and what was expected, and leave the
// working directory exactly as it was (no partial output, earlier files byte-identical).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <string>
#include <vector>

#include "cli_run.hpp"
#include "temporary_directory.hpp"

namespace specshade::cli {
namespace {

namespace fs = std::filesystem;
using test_support::run_cli;

struct BadCase {
  std::vector<std::string> args;
  int status;                          // 1: error in the input or output, 2: bad command line
  std::vector<std::string> fragments;  // each must appear on stderr
};

// Every file below `root` with its bytes, and every directory.
std::map<std::string, std::string> snapshot(const fs::path& root) {
  std::map<std::string, std::string> files;
  for (const auto& entry : fs::recursive_directory_iterator(root)) {
    const std::string name = fs::relative(entry.path(), root).string();
    if (entry.is_directory()) {
      files[name + "/"] = "";
    } else {
      std::ifstream in(entry.path(), std::ios::binary);
      files[name] = std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }
  }
  return files;
}

class CliBadOutput : public ::testing::Test {
 protected:
  void SetUp() override {
    // Earlier outputs that a failed run must leave alone, a file where a directory is
    // expected, and a small scene.
    for (const char* name : {"earlier.csv", "earlier.exr", "earlier.png", "earlier.json"})
      std::ofstream(path(name)) << "earlier " << name << "\n";
    scene_ = write_scene("scene.json", 16, 10);
  }
  void TearDown() override {
    if (fs::exists(dir_.root() / "ro")) fs::permissions(dir_.root() / "ro", fs::perms::owner_all);  // to be removed
  }
  std::string path(const std::string& name) const { return dir_.file(name); }

  std::string write_scene(const std::string& name, long long width, long long height) const {
    std::ofstream(path(name)) << "{\n  \"image\": {\"width\": " << width << ", \"height\": " << height
                              << "},\n  \"lights\": [{}],\n  \"objects\": [{\"shape\": {\"sphere\": {}}, "
                                 "\"material\": {\"constant\": 0.5}, \"model\": {\"type\": \"phong\"}}]\n}\n";
    return path(name);
  }

  // A directory the user may not write into, holding an earlier output. Skipped as root,
  // which may write anyway.
  bool make_read_only_directory() const {
    if (::geteuid() == 0) return false;
    fs::create_directories(dir_.root() / "ro");
    std::ofstream((dir_.root() / "ro" / "earlier.csv").string()) << "earlier\n";
    fs::permissions(dir_.root() / "ro", fs::perms::owner_read | fs::perms::owner_exec | fs::perms::group_read |
                                     fs::perms::group_exec | fs::perms::others_read | fs::perms::others_exec);
    return true;
  }

  // Runs every case; returns how many failed as they must.
  std::size_t expect_clean_failures(const std::vector<BadCase>& cases) {
    std::size_t clear = 0;
    for (const BadCase& c : cases) {
      std::string line;
      for (const auto& a : c.args) line.append(line.empty() ? "" : " ").append(a);
      SCOPED_TRACE(line);
      const auto before = snapshot(dir_.root());
      const auto r = run_cli(c.args);
      bool ok = r.status == c.status;
      EXPECT_EQ(r.status, c.status) << r.err;
      for (const auto& fragment : c.fragments) {
        const bool found = r.err.find(fragment) != std::string::npos;
        EXPECT_TRUE(found) << "stderr lacks \"" << fragment << "\": " << r.err;
        ok = ok && found;
      }
      const bool unchanged = snapshot(dir_.root()) == before;
      EXPECT_TRUE(unchanged) << "the run left files behind or changed them";
      ok = ok && unchanged && r.out.empty();
      EXPECT_TRUE(r.out.empty()) << r.out;
      clear += ok ? 1 : 0;
    }
    tried_ += cases.size();
    clear_ += clear;
    return clear;
  }

  static void TearDownTestSuite() {
    std::cout << "measured: " << tried_ << " malformed command lines, " << clear_
              << " exited non-zero with a clear message and left no file behind\n";
  }

  test_support::TemporaryDirectory dir_;
  std::string scene_;
  static inline std::size_t tried_ = 0, clear_ = 0;
};

TEST_F(CliBadOutput, Colour) {
  expect_clean_failures({
      {{"colour", "-o", path("missing/out.csv")}, 1, {"-o: " + path("missing/out.csv"), "directory", "does not exist"}},
      {{"colour", "-o", path("earlier.csv/out.csv")}, 1, {"-o: ", "earlier.csv' is not a directory"}},
      {{"colour", "-o", dir_.root().string()}, 1, {"-o: " + dir_.root().string(), "it is a directory; expected a file name"}},
      {{"colour", "-o"}, 2, {"--output: 1 required TEXT missing"}},
      // A failure after the check (an unknown illuminant) leaves the earlier file too.
      {{"colour", "--illuminant", "D65x", "-o", path("earlier.csv")}, 1, {"unknown illuminant 'D65x'"}},
  });
}

TEST_F(CliBadOutput, ColourIntoAReadOnlyDirectory) {
  if (!make_read_only_directory()) GTEST_SKIP() << "running as root, which may write into a 0555 directory";
  expect_clean_failures({{{"colour", "-o", path("ro/earlier.csv")}, 1, {"-o: " + path("ro/earlier.csv"), "not writable"}},
                         {{"colour", "-o", path("ro/new.csv")}, 1, {"not writable", "Permission denied"}}});
}

TEST_F(CliBadOutput, Render) {
  const std::string huge = write_scene("huge.json", 1000000, 10);
  const std::string zero = write_scene("zero.json", 0, 10);
  const std::string square = write_scene("square.json", 16384, 16384);
  expect_clean_failures({
      {{"render", scene_, "-o", path("missing/out.exr")}, 1, {"-o: " + path("missing/out.exr"), "does not exist"}},
      // Every output is checked before rendering: the earlier EXR stays as it was.
      {{"render", scene_, "-o", path("earlier.exr"), "--png", path("missing/out.png")}, 1,
       {"--png: " + path("missing/out.png"), "does not exist"}},
      {{"render", scene_, "-o", path("earlier.exr"), "--spectral-exr", path("missing/s.exr")}, 1,
       {"--spectral-exr: " + path("missing/s.exr"), "does not exist"}},
      {{"render", scene_, "-o", path("earlier.exr"), "--png", dir_.root().string()}, 1, {"--png: ", "it is a directory"}},
      {{"render", huge, "-o", path("earlier.exr")}, 1, {huge + ":2: image.width: expected an integer in 1..16384, found 1000000"}},
      {{"render", zero, "-o", path("earlier.exr")}, 1, {zero + ":2: image.width: expected an integer in 1..16384, found 0"}},
      {{"render", square, "-o", path("earlier.exr")}, 1, {square + ":2: image: width * height = 268435456 pixels; at most 2^26"}},
      {{"render", scene_, "--width", "0", "-o", path("earlier.exr")}, 2, {"--width"}},
      {{"render", scene_}, 2, {"an output (-o OUT.exr, -o OUT.png or --png OUT.png) is required"}},
      {{"render", scene_, "-o", path("out.png.exr.txt")}, 2, {"expected a file name like OUT.exr (linear OpenEXR) or OUT.png"}},
      {{"render", scene_, "-o", path("earlier.exr"), "--png", path("out.exr")}, 2, {"--png", "expected a file name like OUT.png"}},
  });
}

TEST_F(CliBadOutput, RenderIntoAReadOnlyDirectory) {
  if (!make_read_only_directory()) GTEST_SKIP() << "running as root, which may write into a 0555 directory";
  expect_clean_failures({{{"render", scene_, "-o", path("ro/out.exr")}, 1, {"-o: " + path("ro/out.exr"), "not writable"}},
                         {{"render", scene_, "-o", path("earlier.exr"), "--png", path("ro/out.png")}, 1,
                          {"--png: " + path("ro/out.png"), "not writable"}}});
}

TEST_F(CliBadOutput, Compare) {
  const std::string huge = write_scene("huge.json", 1000000, 10);
  expect_clean_failures({
      // The report directory is created if missing, but not under a file.
      {{"compare", scene_, "--report", path("earlier.csv/report")}, 1,
       {"--report: " + path("earlier.csv/report"), "is not a directory, so the output directory cannot be created"}},
      // --json is checked before rendering: no report directory appears.
      {{"compare", scene_, "--report", path("report"), "--json", path("missing/m.json")}, 1,
       {"--json: " + path("missing/m.json"), "does not exist"}},
      {{"compare", scene_, "--report", path("report"), "--json", dir_.root().string()}, 1, {"--json: ", "it is a directory"}},
      {{"compare", huge, "--report", path("report")}, 1, {huge + ":2: image.width: expected an integer in 1..16384"}},
      {{"compare", scene_}, 2, {"--report is required"}},
      {{"compare", scene_, "--report", path("report"), "--lights", "infrared"}, 2, {"--lights"}},
  });
}

TEST_F(CliBadOutput, CompareIntoAReadOnlyDirectory) {
  if (!make_read_only_directory()) GTEST_SKIP() << "running as root, which may write into a 0555 directory";
  expect_clean_failures({{{"compare", scene_, "--report", path("ro/report")}, 1,
                          {"--report: " + path("ro/report"), "not writable"}},
                         {{"compare", scene_, "--report", path("ro")}, 1, {"--report: " + path("ro"), "not writable"}}});
}

TEST_F(CliBadOutput, Atlas) {
  expect_clean_failures({
      {{"atlas", "--out", path("earlier.csv/atlas")}, 1, {"--out: " + path("earlier.csv/atlas"), "is not a directory"}},
      {{"atlas", "--out", path("atlas"), "--json", path("missing/m.json")}, 1,
       {"--json: " + path("missing/m.json"), "does not exist"}},
      {{"atlas", "--out", path("atlas"), "--step", "0"}, 2, {"--step: Value 0 not in range"}},
      {{"atlas", "--out", path("atlas"), "--step", "1000000"}, 2, {"--step: Value 1000000 not in range"}},
  });
}

TEST_F(CliBadOutput, AtlasIntoAReadOnlyDirectory) {
  if (!make_read_only_directory()) GTEST_SKIP() << "running as root, which may write into a 0555 directory";
  expect_clean_failures({{{"atlas", "--out", path("ro/atlas")}, 1, {"--out: " + path("ro/atlas"), "not writable"}}});
}

TEST_F(CliBadOutput, Figures) {
  expect_clean_failures({
      {{"figures", "--out", path("earlier.png/figures")}, 1, {"--out: " + path("earlier.png/figures"), "is not a directory"}},
      {{"figures", "--out", path("figures"), "--tile", "0"}, 2, {"--tile: Value 0 not in range 16 to 2048"}},
      {{"figures", "--out", path("figures"), "--tile", "1000000"}, 2, {"--tile: Value 1000000 not in range 16 to 2048"}},
      {{"figures", "--out", path("figures"), "--tile", "-16"}, 2, {"--tile"}},
      {{"figures", "--out", path("figures"), "--tile", "huge"}, 2, {"--tile"}},
  });
}

TEST_F(CliBadOutput, FiguresIntoAReadOnlyDirectory) {
  if (!make_read_only_directory()) GTEST_SKIP() << "running as root, which may write into a 0555 directory";
  expect_clean_failures({{{"figures", "--out", path("ro")}, 1, {"--out: " + path("ro"), "not writable"}},
                         {{"figures", "--out", path("ro/figures")}, 1, {"--out: " + path("ro/figures"), "not writable"}}});
}

// datasets writes to stdout only: it has no output or size option to get wrong.
TEST_F(CliBadOutput, Datasets) {
  expect_clean_failures({
      {{"datasets", "-o", path("earlier.csv")}, 2, {"not expected", "-o"}},
      {{"datasets", "--width", "0"}, 2, {"not expected", "--width"}},
  });
}

}  // namespace
}  // namespace specshade::cli
