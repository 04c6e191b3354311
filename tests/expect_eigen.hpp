#pragma once
// Test support: element-wise expectations on Eigen vectors and matrices, naming the element,
// and the largest absolute element of a difference.

#include <gtest/gtest.h>

#include <Eigen/Core>

namespace specshade::test_support {

inline void expect_matrix_near(const Eigen::Matrix3d& actual, const Eigen::Matrix3d& expected, double tolerance) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(actual(r, c), expected(r, c), tolerance) << "(" << r << ", " << c << ")";
}

inline void expect_near3(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected, double tolerance) {
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(actual[i], expected[i], tolerance) << "component " << i;
}

inline double max_abs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

}  // namespace specshade::test_support
