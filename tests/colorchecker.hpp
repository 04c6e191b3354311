#pragma once
// Test support: the ColorChecker's 24 reflectances, the built-in sample set "colorchecker"
// (BabelColor's average, data/reflectances/colorchecker_babelcolor_avg.csv).

#include "spectral/datasets.hpp"
#include "spectral/sample_sets.hpp"

namespace specshade::test_support {

inline const MultiSpectralDistributions& colorchecker() {
  return dataset(*builtin_sample_set_path("colorchecker")).distributions;
}

}  // namespace specshade::test_support
