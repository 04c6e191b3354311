// `specshade delta-e` and the colour-difference terms behind it: CMC against colour-science's
// tests, the terms' norm, and the command against an independent computation in this test.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.hpp"
#include "spectral/colour/colour_difference.hpp"
#include "spectral/datasets.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"
#include "spectral/sample_colours.hpp"
#include "temporary_directory.hpp"

namespace specshade {
namespace {

using test_support::run_cli;

// colour-science 0.4.6, colour/difference/tests/test_delta_e.py (TestDelta_E_CMC).
TEST(ColourDifference, CMCMatchesColourScience) {
  const Eigen::Vector3d reference(100.0, 21.57210357, 272.22819350);
  EXPECT_NEAR(delta_E_CMC(reference, {100.0, 426.67945353, 72.39590835}), 172.70477129, 1e-7);
  EXPECT_NEAR(delta_E_CMC(reference, {100.0, 74.05216981, 276.45318193}), 20.59732717, 1e-7);
  EXPECT_NEAR(delta_E_CMC(reference, {100.0, 8.32281957, -73.58297716}, 1.0, 1.0), 121.71841479, 1e-7);
  EXPECT_THROW(delta_E_CMC(reference, reference, 0.0, 1.0), InvalidArgument);
}

// ΔE is the norm of its terms (CIEDE2000: plus R_T dC dH), and the terms are signed test -
// reference.
TEST(ColourDifference, TermsComposeTheDifferenceAndCarryTheSign) {
  const Eigen::Vector3d reference(50.0, 20.0, 10.0), test(55.0, 15.0, 14.0);
  for (const auto& terms : {delta_E_CIE1976_terms(reference, test), delta_E_CIE1994_terms(reference, test),
                            delta_E_CMC_terms(reference, test)})
    EXPECT_NEAR(std::hypot(terms.delta_L, terms.delta_C, terms.delta_H), terms.delta_E, 1e-12);
  const auto t76 = delta_E_CIE1976_terms(reference, test);
  EXPECT_DOUBLE_EQ(t76.delta_L, 5.0);
  EXPECT_NEAR(t76.delta_C, std::hypot(15.0, 14.0) - std::hypot(20.0, 10.0), 1e-12);
  EXPECT_GT(t76.delta_H, 0.0);  // hue angle 26.6° -> 43.0°: counter-clockwise
  EXPECT_LT(delta_E_CIE1976_terms(test, reference).delta_H, 0.0);
  EXPECT_DOUBLE_EQ(delta_E_CIE2000_terms(reference, test).delta_E, delta_E_CIE2000(reference, test));
  EXPECT_GT(delta_E_CIE2000_terms(reference, test).delta_L, 0.0);
}

// The ColorChecker's CIELAB under two illuminants, computed here with the library.
std::vector<double> independent_delta_E00(const MultiSpectralDistributions& reference, const SpectralDistribution& light_1,
                                          const MultiSpectralDistributions& test, const SpectralDistribution& light_2) {
  ColourSettings settings;  // the command's defaults: 2°, ASTM E308, 360-780 nm at 5 nm
  const auto a = ColourCalculator(light_1, settings).colours(reference);
  const auto b = ColourCalculator(light_2, settings).colours(test);
  std::vector<double> out;
  for (std::size_t i = 0; i < a.size(); ++i) out.push_back(delta_E_CIE2000(a[i].Lab, b[i].Lab));
  return out;
}

TEST(CliDeltaE, ColorCheckerUnderAnotherIlluminantAgreesWithTheLibrary) {
  const auto r = run_cli({"delta-e", "--format", "json", "--test-illuminant", "A", "colorchecker", "colorchecker"});
  ASSERT_EQ(r.status, 0) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const auto& cc = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  const auto expected = independent_delta_E00(cc, illuminant("D65"), cc, illuminant("A"));
  ASSERT_EQ(json["samples"].size(), 24u);
  double worst = 0;
  for (std::size_t i = 0; i < 24; ++i) {
    EXPECT_EQ(json["samples"][i]["sample"], cc.labels()[i]);
    EXPECT_NEAR(json["samples"][i]["dE"].get<double>(), expected[i], 1e-12) << cc.labels()[i];
    worst = std::max(worst, expected[i]);
  }
  EXPECT_NEAR(json["summary"]["max"].get<double>(), worst, 1e-12);
  EXPECT_GT(worst, 1.0);  // the colour of the light is in CIELAB's own white only in part
  EXPECT_NE(r.err.find("specshade: delta-e (cie2000): 24 samples, mean "), std::string::npos) << r.err;
}

TEST(CliDeltaE, PerturbedCopyInAnotherLayoutMatchedByName) {
  const test_support::TemporaryDirectory dir;
  const auto& cc = dataset("reflectances/colorchecker_babelcolor_avg.csv").distributions;
  // The test set: 2 % brighter plus 0.005, samples as rows, in reverse order, in percent.
  std::string rows = "name";
  for (const double nm : cc.wavelengths_nm()) rows += fmt::format(",{}", nm);
  rows += "\n";
  Eigen::MatrixXd perturbed = (cc.values() * 1.02).array() + 0.005;
  for (Eigen::Index c = perturbed.cols() - 1; c >= 0; --c) {
    rows += cc.labels()[static_cast<std::size_t>(c)];
    for (Eigen::Index i = 0; i < perturbed.rows(); ++i) rows += fmt::format(",{}", 100.0 * perturbed(i, c));
    rows += "\n";
  }
  std::ofstream(dir.file("test.csv")) << rows;
  const auto r = run_cli({"delta-e", "--format", "json", "colorchecker", dir.file("test.csv")});
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("read as percent and divided by 100"), std::string::npos) << r.err;
  const auto json = nlohmann::json::parse(r.out);
  const MultiSpectralDistributions test(cc.wavelengths_nm(), perturbed, cc.labels(), "perturbed");
  const auto expected = independent_delta_E00(cc, illuminant("D65"), test, illuminant("D65"));
  ASSERT_EQ(json["samples"].size(), 24u);
  for (std::size_t k = 0; k < 24; ++k) {
    const std::size_t i = 23 - k;  // the test file's order
    EXPECT_EQ(json["samples"][k]["sample"], cc.labels()[i]);
    EXPECT_NEAR(json["samples"][k]["dE"].get<double>(), expected[i], 1e-9) << cc.labels()[i];
    EXPECT_GT(json["samples"][k]["dL_prime"].get<double>(), 0.0) << cc.labels()[i];  // brighter
  }
  // Quality control: above the limit, the rows are still written, and the status is 3.
  const auto qc = run_cli({"delta-e", "colorchecker", dir.file("test.csv"), "--fail-above", "0.5"});
  EXPECT_EQ(qc.status, 3) << qc.err;
  EXPECT_NE(qc.out.find("\nsample,dE,dL_prime,dC_prime,dH_prime\n"), std::string::npos) << qc.out;
  EXPECT_NE(qc.err.find("above --fail-above 0.5"), std::string::npos) << qc.err;
  EXPECT_EQ(run_cli({"delta-e", "colorchecker", dir.file("test.csv"), "--fail-above", "50"}).status, 0);
}

TEST(CliDeltaE, MethodsMatchingAndErrors) {
  const test_support::TemporaryDirectory dir;
  std::ofstream(dir.file("a.csv")) << "wavelength_nm,x,y\n380,0.1,0.2\n780,0.3,0.4\n";
  std::ofstream(dir.file("b.csv")) << "wavelength_nm,x,z\n380,0.1,0.2\n780,0.3,0.4\n";
  std::ofstream(dir.file("c.csv")) << "380,0.1,0.2\n780,0.3,0.4\n";  // no names
  const auto missing = run_cli({"delta-e", dir.file("a.csv"), dir.file("b.csv")});
  EXPECT_EQ(missing.status, 1);
  EXPECT_NE(missing.err.find("sample 'z' is not in " + dir.file("a.csv")), std::string::npos) << missing.err;
  // By order: b's z against a's y, the same spectrum.
  const auto by_order = run_cli({"delta-e", "--match", "order", dir.file("a.csv"), dir.file("b.csv")});
  ASSERT_EQ(by_order.status, 0) << by_order.err;
  EXPECT_NE(by_order.out.find("\nz,0,"), std::string::npos) << by_order.out;
  EXPECT_EQ(run_cli({"delta-e", dir.file("a.csv"), dir.file("c.csv")}).status, 0);  // unnamed: by order
  for (const char* method : {"cie1976", "cie1994", "cmc", "CIE2000", "CIE 2000"})
    EXPECT_EQ(run_cli({"delta-e", "--method", method, "colorchecker", "colorchecker-ohta"}).status, 0) << method;
  // Names as the library's parser reads them (colour_difference.hpp); the canonical one printed.
  const auto spelt = run_cli({"delta-e", "--format", "json", "--method", "CIE 1994", "colorchecker", "colorchecker-ohta"});
  ASSERT_EQ(spelt.status, 0) << spelt.err;
  EXPECT_EQ(nlohmann::json::parse(spelt.out)["settings"]["method"], "cie1994");
  const auto unknown = run_cli({"delta-e", "--method", "cie2100", "colorchecker", "colorchecker"});
  EXPECT_EQ(unknown.status, 2);
  EXPECT_NE(unknown.err.find("unknown colour difference method 'cie2100' (did you mean 'cie2000'?)"), std::string::npos)
      << unknown.err;
  const auto cmc = run_cli({"delta-e", "--method", "cmc", "--cmc", "1:x", "colorchecker", "colorchecker"});
  EXPECT_EQ(cmc.status, 1);
  EXPECT_NE(cmc.err.find("--cmc: expected l:c"), std::string::npos) << cmc.err;
  EXPECT_EQ(run_cli({"delta-e", "colorchecker"}).status, 2);  // TEST missing
}

}  // namespace
}  // namespace specshade
