// Reflectances outside [0, 1] (spectral/reflectance_range.hpp): the warning names the extreme
// value, its column and wavelength, and how many columns leave the range; none for [0, 1].
#include <gtest/gtest.h>

#include "spectral/datasets.hpp"
#include "spectral/reflectance_range.hpp"
#include "spectral/sample_sets.hpp"

namespace specshade {
namespace {

MultiSpectralDistributions table(Eigen::MatrixXd values) {
  return MultiSpectralDistributions({400, 500, 600}, std::move(values), {"a", "b"}, "t");
}

TEST(ReflectanceRange, NoWarningInsideTheUnitInterval) {
  Eigen::MatrixXd v(3, 2);
  v << 0, 1, 0.5, 0.25, 1, 0;  // the bounds themselves are in range
  EXPECT_EQ(reflectance_range_warning(table(v)), "");
  // The shipped reflectance sets lie in [0, 1].
  for (const auto& name : builtin_sample_set_names())
    EXPECT_EQ(reflectance_range_warning(dataset(*builtin_sample_set_path(name)).distributions), "") << name;
}

TEST(ReflectanceRange, ValuesAboveOneNameTheMaximum) {
  Eigen::MatrixXd v(3, 2);
  v << 0.5, 1.25, 1.01, 0.3, 0.9, 0.2;
  EXPECT_EQ(reflectance_range_warning(table(v)), "values above 1 (max 1.25 in column 'b' at 400 nm; 2 of 2 columns)");
}

TEST(ReflectanceRange, ValuesBelowZeroAndBoth) {
  Eigen::MatrixXd v(3, 2);
  v << 0.5, 0.3, 93.3, -0.002, 0.9, -0.0015;
  EXPECT_EQ(reflectance_range_warning(table(v)),
            "values above 1 (max 93.3 in column 'a' at 500 nm; 1 of 2 columns); "
            "values below 0 (min -0.002 in column 'b' at 500 nm; 1 of 2 columns)");
}

TEST(ReflectanceRange, OneDistribution) {
  const SpectralDistribution s({400, 500, 600}, {0.2, 1.5, 0.4}, "paint");
  EXPECT_EQ(reflectance_range_warning(s), "values above 1 (max 1.5 at 500 nm)");
  EXPECT_EQ(reflectance_range_warning(SpectralDistribution({400, 500}, {0.2, 0.4}, "paint")), "");
}

}  // namespace
}  // namespace specshade
