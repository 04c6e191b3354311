// Integration methods against error on the ColorChecker (analysis/colorchecker_methods.hpp):
// 1 nm brute force is the reference, E308 at 10 nm stays within ~1e-3 ΔE00 under
// D65, point sampling at 10 / 20 nm fails under the fluorescent lamps, and the choice of the
// fastest method meeting a tolerance. No assertion here depends on a time; the table of
// times and errors is printed for the record.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <vector>

#include "analysis/colorchecker_methods.hpp"
#include "analysis/timing_spread.hpp"
#include "colorchecker.hpp"
#include "spectral/integration/astm_e2022.hpp"
#include "spectral/datasets.hpp"
#include "spectral/tristimulus.hpp"
#include "spectral/errors.hpp"
#include "spectral/illuminants.hpp"

namespace specshade {
namespace {

using test_support::colorchecker;
MethodSettings untimed() {
  MethodSettings settings;
  settings.timing_runs = 0;
  settings.setup_runs = 1;
  return settings;
}

const MethodRow& row_named(const std::vector<MethodRow>& rows, const std::string& name) {
  for (const MethodRow& row : rows)
    if (row.name == name) return row;
  throw std::runtime_error("no row " + name);
}

// The largest |ΔXYZ| of a prepared method against the 1 nm reference, and its node count.
std::pair<double, std::size_t> max_XYZ_error(const IntegrationMethod& method, const SpectralDistribution& light) {
  const ReferenceColours reference = reference_colours(light, colorchecker());
  const auto prepared = prepare_method(method, light, colorchecker());
  EXPECT_EQ(prepared->spectrum_count(), 24u);
  std::vector<Eigen::Vector3d> XYZ(24);
  prepared->compute(XYZ);
  double worst = 0.0;
  for (Eigen::Index p = 0; p < 24; ++p)
    worst = std::max(worst, (XYZ[static_cast<std::size_t>(p)] - reference.XYZ.col(p)).cwiseAbs().maxCoeff());
  return {worst, prepared->wavelength_count()};
}

TEST(ColorCheckerMethods, BruteForce1nmIsTheReference) {
  for (const char* name : {"D65", "A", "F2", "F11"}) {
    const auto light = illuminant(name);
    EXPECT_NEAR(reference_colours(light, colorchecker()).white_XYZ[1], 100.0, 1e-12);
    const auto [worst, nodes] = max_XYZ_error({MethodFamily::BruteForce, 1}, light);
    EXPECT_EQ(nodes, 401u);
    EXPECT_LE(worst, 1e-12) << name;  // XYZ up to ~100: ~1e-14 relative
  }
}

// The 1 nm reference folded onto the patches' own 36 wavelengths (their interpolation is a
// matrix): the reference to rounding with 36 values per spectrum.
TEST(ColorCheckerMethods, FoldedReferenceIsExactOnTheDataGrid) {
  for (const char* name : {"D65", "A", "F2", "F11"}) {
    const auto [worst, nodes] = max_XYZ_error({MethodFamily::ExactPath, 0}, illuminant(name));
    EXPECT_EQ(nodes, 36u);
    EXPECT_LE(worst, 1e-11) << name;
  }
}

TEST(ColorCheckerMethods, ErrorsOfTheStandardAndOfPointSampling) {
  std::vector<std::vector<MethodRow>> tables;
  for (const char* name : {"D65", "A", "F2", "F11"}) tables.push_back(evaluate_colorchecker_methods(illuminant(name), untimed()));
  const auto& d65 = tables[0];
  const auto& a = tables[1];
  ASSERT_EQ(d65.size(), studied_integration_methods().size());
  for (const auto& rows : tables) {
    EXPECT_LE(row_named(rows, "brute force 1 nm").delta_E00_max, 1e-10);
    for (const MethodRow& row : rows) {
      EXPECT_TRUE(std::isnan(row.ns_per_spectrum));
      EXPECT_TRUE(std::isfinite(row.delta_E00_max)) << row.name;
      EXPECT_LE(row.delta_E00_mean, row.delta_E00_p95 + 1e-15);
      EXPECT_LE(row.delta_E00_p95, row.delta_E00_max + 1e-15);
    }
  }
  // ASTM E308 at 10 nm (the light folded in at 1 nm) is the 1 nm result to a few 1e-3 ΔE00 for
  // the smooth lights (measured 4.7e-3 under D65, 3.8e-3 under A): the rest is the patches'
  // interpolation (see E308Is1nmWithLagrangeInterpolatedReflectances).
  EXPECT_LE(row_named(d65, "ASTM E308 10 nm").delta_E00_max, 1e-2);
  EXPECT_LE(row_named(a, "ASTM E308 10 nm").delta_E00_max, 1e-2);
  // Point sampling misses the mercury lines of F2 and F11 (435.8 and 546.1 nm, in the 435 and
  // 545 nm bins of the 5 nm tables); E308 with the lamp folded in does not.
  for (std::size_t i : {2u, 3u}) {
    const auto& rows = tables[i];
    const char* lamp = i == 2 ? "F2" : "F11";
    const double bf10 = row_named(rows, "brute force 10 nm").delta_E00_max;
    const double bf20 = row_named(rows, "brute force 20 nm").delta_E00_max;
    const double e308_10 = row_named(rows, "ASTM E308 10 nm").delta_E00_max;
    const double e308_20 = row_named(rows, "ASTM E308 20 nm").delta_E00_max;
    std::printf("[ measured ] %s point sampling max dE00: 10 nm %.2f (mean %.2f), 20 nm %.2f (mean %.2f); "
                "E308 10 nm %.4f, 20 nm %.4f; brute force 5 nm %.2e\n",
                lamp, bf10, row_named(rows, "brute force 10 nm").delta_E00_mean, bf20,
                row_named(rows, "brute force 20 nm").delta_E00_mean, e308_10, e308_20,
                row_named(rows, "brute force 5 nm").delta_E00_max);
    EXPECT_GT(bf10, 2.0) << lamp;
    EXPECT_GT(bf20, 2.0) << lamp;
    EXPECT_LT(e308_10, 0.1 * bf10) << lamp;
    // At 5 nm the lamp's own 5 nm table is sampled at every node: 1 nm only adds its linear
    // interpolation between them.
    EXPECT_LT(row_named(rows, "brute force 5 nm").delta_E00_max, 0.5) << lamp;
  }
  std::printf("[ measured ] D65 max dE00: E308 10 nm %.1e, 20 nm %.1e; brute force 5 nm %.1e, 10 nm %.1e\n",
              row_named(d65, "ASTM E308 10 nm").delta_E00_max, row_named(d65, "ASTM E308 20 nm").delta_E00_max,
              row_named(d65, "brute force 5 nm").delta_E00_max, row_named(d65, "brute force 10 nm").delta_E00_max);
  // Under D65 Gauss quadrature and Peercy converge with their parameter.
  EXPECT_LT(row_named(d65, "Gauss k=16").delta_E00_max, row_named(d65, "Gauss k=3").delta_E00_max);
  EXPECT_LT(row_named(d65, "Peercy m=12").delta_E00_max, row_named(d65, "Peercy m=3").delta_E00_max);
  EXPECT_LT(row_named(d65, "hero visible x64").delta_E00_mean, row_named(d65, "hero visible x1").delta_E00_mean);
}

// What separates E308 at 10 nm from the reference: the 1 nm sum over reflectances interpolated
// from the 10 nm nodes by E2022's Lagrange rule (instead of the patches' Sprague) is E308.
TEST(ColorCheckerMethods, E308Is1nmWithLagrangeInterpolatedReflectances) {
  const auto light = illuminant("D65");
  const auto prepared = prepare_method({MethodFamily::ASTME308, 10}, light, colorchecker());
  std::vector<Eigen::Vector3d> XYZ(24);
  prepared->compute(XYZ);
  const Eigen::MatrixXd L = lagrange_interpolation_matrix_ASTME2022(401, 10);  // 1 nm from 10 nm
  const Eigen::MatrixXd R10 = colorchecker().resampled(SpectralShape{380, 780, 10}.wavelengths_nm()).values();
  const Eigen::MatrixXd R_lagrange = L * R10;
  const auto weights = tristimulus_weights(Observer::CIE1931_2deg, &light, TristimulusMethod::Integration, {380, 780, 1});
  const Eigen::Matrix3Xd expected = weights.matrix * R_lagrange;
  const ReferenceColours reference = reference_colours(light, colorchecker());
  double worst = 0.0, worst_vs_sprague = 0.0;
  for (Eigen::Index p = 0; p < 24; ++p) {
    worst = std::max(worst, (XYZ[static_cast<std::size_t>(p)] - expected.col(p)).cwiseAbs().maxCoeff());
    worst_vs_sprague = std::max(worst_vs_sprague, (XYZ[static_cast<std::size_t>(p)] - reference.XYZ.col(p)).cwiseAbs().maxCoeff());
  }
  std::printf("[ measured ] D65, E308 10 nm: max |dXYZ| %.1e vs 1 nm over Lagrange-interpolated patches, %.1e vs the "
              "Sprague-interpolated reference\n", worst, worst_vs_sprague);
  EXPECT_LE(worst, 1e-11);
  EXPECT_GT(worst_vs_sprague, 1e3 * worst);
}

TEST(ColorCheckerMethods, HeroRowsAreDeterministic) {
  const auto light = illuminant("F11");
  const std::vector<IntegrationMethod> hero{{MethodFamily::HeroWavelength, 4, HeroPdf::Visible},
                                            {MethodFamily::HeroWavelength, 4, HeroPdf::Uniform}};
  const auto first = evaluate_methods(light, colorchecker(), hero, untimed());
  const auto second = evaluate_methods(light, colorchecker(), hero, untimed());
  ASSERT_EQ(first.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) EXPECT_EQ(first[i].delta_E00_max, second[i].delta_E00_max);
  EXPECT_NE(first[0].delta_E00_max, first[1].delta_E00_max);
  EXPECT_EQ(first[0].wavelengths, 16u);
  MethodSettings other_seed = untimed();
  other_seed.hero_seed = 1;
  EXPECT_NE(evaluate_methods(light, colorchecker(), hero, other_seed)[0].delta_E00_max, first[0].delta_E00_max);
}

// A pick is tied with another row meeting the tolerance when their medians are closer than
// the larger spread (min–max of the runs) of the two.
TEST(ColorCheckerMethods, TiedWithinToleranceUsesTheSpreadOfTheRuns) {
  const auto row = [](const char* name, double median, double min, double max, double dE) {
    MethodRow r;
    r.name = name;
    r.ns_per_spectrum = median;
    r.ns_min = min;
    r.ns_max = max;
    r.delta_E00_max = dE;
    return r;
  };
  const std::vector<MethodRow> rows{row("exact", 100, 95, 130, 0.0), row("rgb", 90, 88, 92, 0.001),
                                    row("far", 200, 199, 201, 0.0), row("inaccurate", 101, 100, 102, 5.0)};
  const MethodRow best = *fastest_within_tolerance(rows, 0.01);
  EXPECT_EQ(best.name, "rgb");
  const auto ties = tied_within_tolerance(rows, best, 0.01);
  ASSERT_EQ(ties.size(), 1u);  // exact: |100 − 90| <= its spread 35; far: 110 > 4; inaccurate fails the tolerance
  EXPECT_EQ(ties[0].name, "exact");
  EXPECT_TRUE(tied_within_tolerance(rows, row("far", 200, 199, 201, 0.0), 0.0).empty());  // exact 100: 100 > 35
  EXPECT_TRUE(tied(TimingSpread{1.0, 0.9, 1.1}, TimingSpread{1.15, 1.1, 1.2}));
  EXPECT_FALSE(tied(TimingSpread{1.0, 0.99, 1.01}, TimingSpread{1.15, 1.14, 1.16}));
  const TimingSpread s = timing_spread({3.0, 1.0, 2.0, 10.0});
  EXPECT_EQ(s.min, 1.0);
  EXPECT_EQ(s.max, 10.0);
  EXPECT_EQ(s.median, 2.5);  // numpy.percentile([1, 2, 3, 10], 50)
  EXPECT_TRUE(std::isnan(timing_spread({}).median));
}

TEST(ColorCheckerMethods, FastestWithinToleranceOnSyntheticRows) {
  const auto row = [](const char* name, double ns, double max) {
    MethodRow r;
    r.name = name;
    r.ns_per_spectrum = ns;
    r.delta_E00_max = max;
    return r;
  };
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<MethodRow> rows{row("exact slow", 400, 0.0),   row("good", 90, 0.4),   row("fast bad", 10, 5.0),
                                    row("tie worse", 90, 0.45),    row("medium", 50, 0.9), row("untimed", nan, 0.0),
                                    row("broken", 5, nan)};
  EXPECT_EQ(fastest_within_tolerance(rows, 1.0)->name, "medium");
  EXPECT_EQ(fastest_within_tolerance(rows, 0.9)->name, "medium");  // <= tolerance
  EXPECT_EQ(fastest_within_tolerance(rows, 0.5)->name, "good");    // tie at 90 ns: the smaller error
  EXPECT_EQ(fastest_within_tolerance(rows, 0.1)->name, "exact slow");
  EXPECT_EQ(fastest_within_tolerance(rows, 10.0)->name, "fast bad");
  EXPECT_FALSE(fastest_within_tolerance(std::vector<MethodRow>{row("bad", 1, 2.0)}, 1.0).has_value());
  EXPECT_FALSE(fastest_within_tolerance(std::vector<MethodRow>{}, 1.0).has_value());
  EXPECT_THROW(fastest_within_tolerance(rows, -1.0), InvalidArgument);
  EXPECT_THROW(fastest_within_tolerance(rows, nan), InvalidArgument);
}

TEST(ColorCheckerMethods, RejectsUnsupportedParameters) {
  const auto light = illuminant("D65");
  EXPECT_THROW(prepare_method({MethodFamily::ASTME308, 7}, light, colorchecker()), InvalidArgument);
  EXPECT_THROW(prepare_method({MethodFamily::LinearBasis, 0}, light, colorchecker()), InvalidArgument);
  EXPECT_THROW(prepare_method({MethodFamily::GaussianQuadrature, 0}, light, colorchecker()), InvalidArgument);
  EXPECT_THROW(prepare_method({MethodFamily::HeroWavelength, 0}, light, colorchecker()), InvalidArgument);
  EXPECT_THROW(prepare_method({MethodFamily::BruteForce, 3}, light, colorchecker()), InvalidArgument);
}

// The study's table for the four lights, timed (times are printed, never asserted).
TEST(ColorCheckerMethods, PrintsTheTimedTableForFourLights) {
  for (const char* name : {"D65", "A", "F2", "F11"}) {
    const auto rows = evaluate_colorchecker_methods(illuminant(name));
    ASSERT_EQ(rows.size(), studied_integration_methods().size());
    std::printf("[ measured ] ColorChecker under %s (CIE 1931 2 deg, 380-780 nm, vs 1 nm brute force):\n", name);
    const std::string table = format_method_table(rows);
    std::size_t begin = 0;
    while (begin < table.size()) {
      const std::size_t end = table.find('\n', begin);
      std::printf("[ measured ]   %s\n", table.substr(begin, end - begin).c_str());
      begin = end + 1;
    }
    for (double tolerance : {0.1, 0.5, 1.0}) {
      const auto best = fastest_within_tolerance(rows, tolerance);
      ASSERT_TRUE(best.has_value());  // 1 nm brute force always qualifies
      std::printf("[ measured ]   fastest with max dE00 <= %.1f: %s (%.1f ns/spectrum, max %.2e)\n", tolerance,
                  best->name.c_str(), best->ns_per_spectrum, best->delta_E00_max);
    }
    for (const MethodRow& row : rows) {
      EXPECT_TRUE(std::isfinite(row.ns_per_spectrum)) << row.name;
      EXPECT_TRUE(std::isfinite(row.setup_ns)) << row.name;
    }
  }
}

}  // namespace
}  // namespace specshade
