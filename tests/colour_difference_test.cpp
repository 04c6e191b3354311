#include "spectral/colour/colour_difference.hpp"

#include <gtest/gtest.h>

#include "reference_tables.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "spectral/errors.hpp"

namespace specshade {
namespace {

struct SharmaPair {
  int pair = 0;
  Eigen::Vector3d Lab_1;
  Eigen::Vector3d Lab_2;
  double delta_E_00 = 0.0;
};

// G. Sharma, W. Wu, E. N. Dalal, "The CIEDE2000 color-difference formula: implementation notes,
// supplementary test data, and mathematical observations", Color Res. Appl. 30(1), 21-30, 2005,
// Table 1 (34 pairs, ΔE00 to 4 decimals, kL = kC = kH = 1); see tests/reference/README.md.
std::vector<SharmaPair> read_sharma_pairs() {
  std::vector<SharmaPair> pairs;
  for (const auto& row : test_support::read_reference("sharma2005_ciede2000.csv")) {
    // pair,L1,a1,b1,L2,a2,b2,dE00_published
    EXPECT_EQ(row.values.size(), 7u) << "pair " << row.name;
    if (row.values.size() != 7) continue;
    const auto& v = row.values;
    pairs.push_back({std::stoi(row.name), Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5]), v[6]});
  }
  return pairs;
}

TEST(DeltaE, CIE2000MatchesAll34SharmaPairs) {
  const std::vector<SharmaPair> pairs = read_sharma_pairs();
  ASSERT_EQ(pairs.size(), 34u);
  double worst = 0;
  for (const SharmaPair& p : pairs) {
    EXPECT_NEAR(delta_E_CIE2000(p.Lab_1, p.Lab_2), p.delta_E_00, 1e-4) << "Sharma pair " << p.pair;
    worst = std::max(worst, std::abs(delta_E_CIE2000(p.Lab_1, p.Lab_2) - p.delta_E_00));
    // Sharma et al. note that ΔE00 is symmetric; our implementation is exactly so.
    EXPECT_NEAR(delta_E_CIE2000(p.Lab_2, p.Lab_1), delta_E_CIE2000(p.Lab_1, p.Lab_2), 1e-13) << "pair " << p.pair;
  }
  std::printf("[ measured ] Sharma 2005, 34 pairs: max |dE00 - published| = %.2e (published to 4 decimals)\n", worst);
}

TEST(DeltaE, CIE2000OppositeHuePairsTakeTheDocumentedBranch) {
  // Sharma pairs 13-15 straddle |h'1 - h'2| = 180°: pair 14 (exactly opposite hues) must use the
  // "<= 180°" branch, giving the published 4.8045 (pair 15, just past 180°, gives 4.7461).
  EXPECT_NEAR(delta_E_CIE2000(Eigen::Vector3d(50.0, -0.001, 2.49), Eigen::Vector3d(50.0, 0.001, -2.49)), 4.8045,
              1e-4);
  EXPECT_NEAR(delta_E_CIE2000(Eigen::Vector3d(50.0, -0.001, 2.49), Eigen::Vector3d(50.0, 0.0011, -2.49)), 4.7461,
              1e-4);
  // Pairs 9-12 straddle it from the other side.
  EXPECT_NEAR(delta_E_CIE2000(Eigen::Vector3d(50.0, 2.49, -0.001), Eigen::Vector3d(50.0, -2.49, 0.001)), 7.1792,
              1e-4);
}

TEST(DeltaE, CIE2000MatchesColourScience) {
  // colour-science colour/difference/tests/test_delta_e.py, TestDelta_E_CIE2000.
  const Eigen::Vector3d reference(100.0, 21.57210357, 272.22819350);
  EXPECT_NEAR(delta_E_CIE2000(reference, Eigen::Vector3d(100.0, 426.67945353, 72.39590835)), 94.03564903, 1e-7);
  EXPECT_NEAR(delta_E_CIE2000(reference, Eigen::Vector3d(100.0, 74.05216981, 276.45318193)), 14.87906419, 1e-7);
  EXPECT_NEAR(delta_E_CIE2000(reference, Eigen::Vector3d(100.0, 8.32281957, -73.58297716)), 68.23111251, 1e-7);
  // textiles=True there means k_L = 2.
  EXPECT_NEAR(delta_E_CIE2000(reference, Eigen::Vector3d(50.0, 426.67945353, 72.39590835), 2.0), 95.79205352, 1e-7);
  EXPECT_NEAR(delta_E_CIE2000(reference, Eigen::Vector3d(50.0, 74.05216981, 276.45318193), 2.0), 23.55420943, 1e-7);
  EXPECT_NEAR(delta_E_CIE2000(reference, Eigen::Vector3d(50.0, 8.32281957, -73.58297716), 2.0), 70.63213819, 1e-7);
}

TEST(DeltaE, CIE2000WeightsScaleTheirTerms) {
  // A pure lightness difference at L̄' = 50 (S_L = 1) is ΔL' / k_L.
  const Eigen::Vector3d grey_1(45.0, 0.0, 0.0), grey_2(55.0, 0.0, 0.0);
  EXPECT_NEAR(delta_E_CIE2000(grey_1, grey_2), 10.0, 1e-12);
  EXPECT_NEAR(delta_E_CIE2000(grey_1, grey_2, 2.0), 5.0, 1e-12);
  EXPECT_NEAR(delta_E_CIE2000(grey_1, grey_2, 1.0, 3.0, 3.0), 10.0, 1e-12);
  EXPECT_THROW(delta_E_CIE2000(grey_1, grey_2, 0.0), InvalidArgument);
  EXPECT_THROW(delta_E_CIE2000(grey_1, grey_2, 1.0, -1.0), InvalidArgument);
}

TEST(DeltaE, CIE1994MatchesColourScience) {
  // colour-science colour/difference/tests/test_delta_e.py, TestDelta_E_CIE1994.
  const Eigen::Vector3d reference(100.0, 21.57210357, 272.22819350);
  const Eigen::Vector3d s1(100.0, 426.67945353, 72.39590835);
  const Eigen::Vector3d s2(100.0, 74.05216981, 276.45318193);
  const Eigen::Vector3d s3(100.0, 8.32281957, -73.58297716);
  EXPECT_NEAR(delta_E_CIE1994(reference, s1), 83.779225500887094, 1e-7);
  EXPECT_NEAR(delta_E_CIE1994(reference, s2), 10.053931954553839, 1e-7);
  EXPECT_NEAR(delta_E_CIE1994(reference, s3), 57.535453706667425, 1e-7);
  EXPECT_NEAR(delta_E_CIE1994(reference, s1, CIE1994Application::Textiles), 88.335553057506502, 1e-7);
  EXPECT_NEAR(delta_E_CIE1994(reference, s2, CIE1994Application::Textiles), 10.612657890048272, 1e-7);
  EXPECT_NEAR(delta_E_CIE1994(reference, s3, CIE1994Application::Textiles), 60.368687261063329, 1e-7);
  // The first colour is the reference: swapping changes the result.
  EXPECT_GT(std::abs(delta_E_CIE1994(s1, reference) - delta_E_CIE1994(reference, s1)), 1.0);
}

TEST(DeltaE, CIE1976IsEuclidean) {
  // colour-science test values (also ΔE*ab of the CIE 1994 test colours).
  const Eigen::Vector3d reference(100.0, 21.57210357, 272.22819350);
  EXPECT_NEAR(delta_E_CIE1976(reference, Eigen::Vector3d(100.0, 426.67945353, 72.39590835)), 451.713301974, 1e-8);
  EXPECT_NEAR(delta_E_CIE1976(reference, Eigen::Vector3d(100.0, 74.05216981, 276.45318193)), 52.6498611564, 1e-8);
  EXPECT_NEAR(delta_E_CIE1976(reference, Eigen::Vector3d(100.0, 8.32281957, -73.58297716)), 346.064891718, 1e-8);
  EXPECT_DOUBLE_EQ(delta_E_CIE1976(Eigen::Vector3d(50, 1, 2), Eigen::Vector3d(53, 5, 2)), 5.0);
}

TEST(DeltaE, ZeroForIdenticalColoursAndSymmetric) {
  const std::vector<Eigen::Vector3d> colours = {
      {50.0, 0.0, 0.0}, {60.2574, -34.0099, 36.2677}, {0.0, 0.0, 0.0}, {100.0, 21.57210357, 272.22819350}, {5, -0.0, 0.0}};
  for (const Eigen::Vector3d& c : colours) {
    EXPECT_EQ(delta_E_CIE1976(c, c), 0.0);
    EXPECT_EQ(delta_E_CIE1994(c, c), 0.0);
    EXPECT_EQ(delta_E_CIE1994(c, c, CIE1994Application::Textiles), 0.0);
    EXPECT_EQ(delta_E_CIE2000(c, c), 0.0);
    for (const Eigen::Vector3d& d : colours) {
      EXPECT_EQ(delta_E_CIE1976(c, d), delta_E_CIE1976(d, c));
      EXPECT_NEAR(delta_E_CIE2000(c, d), delta_E_CIE2000(d, c), 1e-12);
      EXPECT_GE(delta_E_CIE2000(c, d), 0.0);
    }
  }
}

// One parser for `specshade delta-e --method` and the Python module: any case, separators
// ignored (colour-science's "CIE 2000"), the nearest name in the error.
TEST(DeltaE, MethodNamesParseAndDispatchToTheFormulas) {
  EXPECT_EQ(parse_delta_E_method("cie2000"), DeltaEMethod::CIE2000);
  EXPECT_EQ(parse_delta_E_method("CIE 2000"), DeltaEMethod::CIE2000);
  EXPECT_EQ(parse_delta_E_method("CIEDE2000"), DeltaEMethod::CIE2000);
  EXPECT_EQ(parse_delta_E_method("cie-1976"), DeltaEMethod::CIE1976);
  EXPECT_EQ(parse_delta_E_method("Cie_1994"), DeltaEMethod::CIE1994);
  EXPECT_EQ(parse_delta_E_method("CMC"), DeltaEMethod::CMC);
  for (DeltaEMethod m : {DeltaEMethod::CIE1976, DeltaEMethod::CIE1994, DeltaEMethod::CIE2000, DeltaEMethod::CMC})
    EXPECT_EQ(parse_delta_E_method(to_string(m)), m);
  EXPECT_EQ(to_string(DeltaEMethod::CIE2000), "cie2000");
  try {
    parse_delta_E_method("CIE 2100");
    ADD_FAILURE() << "no exception";
  } catch (const InvalidArgument& e) {
    EXPECT_STREQ(e.what(), "unknown colour difference method 'CIE 2100' (did you mean 'cie2000'?) (expected cie1976, "
                           "cie1994, cie2000 or cmc)");
  }
  EXPECT_THROW(parse_delta_E_method(""), InvalidArgument);
  EXPECT_THROW(parse_delta_E_method("din99"), InvalidArgument);

  const Eigen::Vector3d a(50.0, 20.0, 10.0), b(55.0, 15.0, 14.0);
  DeltaEParameters p;
  p.application = CIE1994Application::Textiles;
  p.l = 1.0;
  p.k_L = 2.0;
  EXPECT_EQ(delta_E(DeltaEMethod::CIE1976, a, b, p), delta_E_CIE1976(a, b));
  EXPECT_EQ(delta_E(DeltaEMethod::CIE1994, a, b, p), delta_E_CIE1994(a, b, CIE1994Application::Textiles));
  EXPECT_EQ(delta_E(DeltaEMethod::CIE2000, a, b, p), delta_E_CIE2000(a, b, 2.0));
  EXPECT_EQ(delta_E(DeltaEMethod::CMC, a, b, p), delta_E_CMC(a, b, 1.0, 1.0));
  EXPECT_EQ(delta_E(DeltaEMethod::CMC, a, b), delta_E_CMC(a, b));  // defaults: l:c = 2:1
  EXPECT_EQ(delta_E_terms(DeltaEMethod::CIE2000, a, b, p).delta_E, delta_E_CIE2000(a, b, 2.0));
  EXPECT_EQ(delta_E_terms(DeltaEMethod::CMC, a, b, p).delta_L, delta_E_CMC_terms(a, b, 1.0, 1.0).delta_L);
}

TEST(DeltaE, RejectsNonFiniteInput) {
  const Eigen::Vector3d ok(50, 1, 1), bad(50, NAN, 1);
  EXPECT_THROW(delta_E_CIE1976(ok, bad), InvalidArgument);
  EXPECT_THROW(delta_E_CIE1994(bad, ok), InvalidArgument);
  EXPECT_THROW(delta_E_CIE2000(ok, Eigen::Vector3d(INFINITY, 0, 0)), InvalidArgument);
}

}  // namespace
}  // namespace specshade
