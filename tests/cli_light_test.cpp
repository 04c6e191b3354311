// `specshade light`: photometry (K_m = 683.002 lm/W), chromaticity, CCT/Duv and the colour
// rendering indices of light sources, as CSV and JSON; and standard input through CTest
// (tests/CMakeLists.txt: cli_light_stdin).
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "spectral/cmfs.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::run_cli;

TEST(CliLight, NamedLampsMatchPublishedValues) {
  const auto r = run_cli({"light", "--format", "json", "F2", "fl11", "A"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  ASSERT_EQ(json["samples"].size(), 3u);
  const auto& f2 = json["samples"][0];
  EXPECT_EQ(f2["sample"], "F2");
  // CIE 015:2018 Table 10.1 (F2): x 0.3721, y 0.3751, CCT 4230 K, Ra 64; TM-30-20 (IES
  // spreadsheet, as recorded in colour-science's tests): Rf 70, Rg 86.
  EXPECT_NEAR(f2["x"].get<double>(), 0.3721, 5e-5);
  EXPECT_NEAR(f2["y"].get<double>(), 0.3751, 5e-5);
  EXPECT_EQ(f2["XYZ_interval_nm"].get<double>(), 5.0);  // summed at the table's own 5 nm, as CIE 015
  EXPECT_NEAR(f2["CCT_K"].get<double>(), 4230.0, 10.0);
  EXPECT_NEAR(f2["CRI_Ra"].get<double>(), 64.0, 0.5);
  EXPECT_EQ(f2["CRI_R"].size(), 14u);
  EXPECT_NEAR(f2["TM30_Rf"].get<double>(), 70.0, 0.5);
  EXPECT_NEAR(f2["TM30_Rg"].get<double>(), 86.0, 0.5);
  EXPECT_DOUBLE_EQ(f2["CFI_Rf"].get<double>(), f2["TM30_Rf"].get<double>());
  EXPECT_DOUBLE_EQ(f2["Y"].get<double>(), 100.0);  // a named illuminant is relative
  EXPECT_EQ(json["samples"][1]["sample"], "fl11");  // FL11 = F11 (colour-science's name)
  EXPECT_NEAR(json["samples"][1]["CRI_Ra"].get<double>(), 83.0, 0.5);  // CIE 015: 83
  EXPECT_NEAR(json["samples"][2]["CRI_Ra"].get<double>(), 100.0, 0.01);  // A is its own reference
  EXPECT_NEAR(json["samples"][2]["Duv"].get<double>(), 0.0, 1e-4);
  EXPECT_NE(json["settings"]["CRI_method"].get<std::string>().find("CIE 13.3-1995"), std::string::npos);
}

TEST(CliLight, AbsoluteRadianceAndIrradiance) {
  const test_support::TemporaryDirectory dir;
  {
    std::ofstream f(dir.file("flat.csv"));
    f << "wavelength_nm,flat\n";
    for (int nm = 360; nm <= 830; ++nm) f << nm << ",0.01\n";
  }
  // L_v = K_m Σ L_e,λ ȳ Δλ with Δλ = 1 nm, summed here independently.
  double sum_ybar = 0;
  const auto& cmfs = cmfs_XYZ(Observer::CIE1931_2deg);
  for (Eigen::Index i = 0; i < cmfs.values().rows(); ++i) sum_ybar += cmfs.values()(i, 1);
  const double expected_Y = 683.002 * 0.01 * sum_ybar;
  for (const char* units : {"radiance", "irradiance"}) {
    const auto r = run_cli({"light", "--format", "json", "--units", units, dir.file("flat.csv")});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto json = nlohmann::json::parse(r.out);
    EXPECT_NEAR(json["samples"][0]["Y"].get<double>(), expected_Y, 1e-9 * expected_Y) << units;
    EXPECT_NE(json["settings"]["Y"].get<std::string>().find(std::string(units) == "radiance" ? "cd/m2" : "lx"),
              std::string::npos);
  }
  // CSV: the columns scripts rely on.
  const auto csv = run_cli({"light", dir.file("flat.csv"), "-o", "-"});
  ASSERT_EQ(csv.status, 0) << csv.err;
  EXPECT_NE(csv.out.find("\nsample,X,Y,Z,x,y,u_prime,v_prime,CCT_K,Duv,CRI_Ra,CRI_R1,"), std::string::npos) << csv.out;
  EXPECT_NE(csv.out.find(",CRI_R14,CFI_Rf,TM30_Rf,TM30_Rg,CRI_reference,CFI_reference,XYZ_interval_nm\n"), std::string::npos);
}

TEST(CliLight, SpectraThatCannotBeRatedAreErrors) {
  const test_support::TemporaryDirectory dir;
  std::ofstream(dir.file("short.csv")) << "wavelength_nm,narrow\n450,0\n500,1\n550,0\n";
  const auto r = run_cli({"light", dir.file("short.csv")});
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("narrow"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("380"), std::string::npos) << r.err;  // says what range it needs
  EXPECT_TRUE(r.out.empty());
  EXPECT_EQ(run_cli({"light", "F13"}).status, 1);
}

}  // namespace
}  // namespace specshade
