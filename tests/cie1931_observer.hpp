#pragma once
// Test support: the CIE 1931 2° colour-matching functions, and the row that picks Y out of XYZ.

#include <Eigen/Core>

#include "spectral/cmfs.hpp"

namespace specshade::test_support {

inline const Eigen::RowVector3d kY(0.0, 1.0, 0.0);
inline const MultiSpectralDistributions& xyz() { return cmfs_XYZ(Observer::CIE1931_2deg); }

}  // namespace specshade::test_support
