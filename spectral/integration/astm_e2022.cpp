#include "spectral/integration/astm_e2022.hpp"

#include <string>

#include "spectral/errors.hpp"

namespace specshade {

namespace {

Eigen::Index idx(std::size_t i) { return static_cast<Eigen::Index>(i); }

void check_interval(std::size_t interval_nm, const char* who) {
  if (interval_nm < 2)
    throw InvalidArgument(std::string(who) + ": the measurement interval must be >= 2 nm (1 nm data need no weights), got " +
                          std::to_string(interval_nm) + " nm");
}

// Number of measurement wavelengths among count_1nm wavelengths spaced 1 nm from the first.
std::size_t measurement_count(std::size_t count_1nm, std::size_t interval_nm, const char* who) {
  const std::size_t count = count_1nm == 0 ? 0 : (count_1nm - 1) / interval_nm + 1;
  if (count < 3)
    throw InvalidArgument(std::string(who) + ": ASTM E2022 needs at least three measurement wavelengths (two " +
                          std::to_string(interval_nm) + " nm intervals), got " + std::to_string(count) + " from " +
                          std::to_string(count_1nm) + " 1 nm values");
  return count;
}

}  // namespace

Eigen::VectorXd lagrange_coefficients(double r, std::size_t n) {
  if (n == 0) throw InvalidArgument("lagrange_coefficients: needs at least one node");
  // L_j(r) = prod_{i != j} (r - i) / (j - i), nodes 0 .. n-1.
  Eigen::VectorXd L(idx(n));
  for (std::size_t j = 0; j < n; ++j) {
    double product = 1.0;
    for (std::size_t i = 0; i < n; ++i)
      if (i != j)
        product *= (r - static_cast<double>(i)) / (static_cast<double>(j) - static_cast<double>(i));
    L(idx(j)) = product;
  }
  return L;
}

Eigen::MatrixXd lagrange_coefficients_ASTME2022(std::size_t interval_nm, LagrangeInterval type) {
  check_interval(interval_nm, "lagrange_coefficients_ASTME2022");
  // r = 1/n ... (n-1)/n inside [node 0, node 1] (Boundary), or inside [node 1, node 2] (Inner).
  const std::size_t nodes = type == LagrangeInterval::Boundary ? 3 : 4;
  const double offset = type == LagrangeInterval::Boundary ? 0.0 : 1.0;
  Eigen::MatrixXd c(idx(interval_nm - 1), idx(nodes));
  for (std::size_t h = 1; h < interval_nm; ++h)
    c.row(idx(h - 1)) =
        lagrange_coefficients(offset + static_cast<double>(h) / static_cast<double>(interval_nm), nodes).transpose();
  return c;
}

Eigen::MatrixXd tristimulus_weighting_factors_ASTME2022(const Eigen::Ref<const Eigen::MatrixXd>& cmfs_1nm,
                                                        const Eigen::Ref<const Eigen::VectorXd>& illuminant_1nm,
                                                        std::size_t interval_nm) {
  constexpr const char* who = "tristimulus_weighting_factors_ASTME2022";
  check_interval(interval_nm, who);
  if (cmfs_1nm.rows() != illuminant_1nm.rows())
    throw InvalidArgument(std::string(who) + ": " + std::to_string(cmfs_1nm.rows()) + " colour-matching values but " +
                          std::to_string(illuminant_1nm.rows()) + " illuminant values");
  const std::size_t w_c = static_cast<std::size_t>(cmfs_1nm.rows());  // 1 nm wavelengths
  const std::size_t i_c = measurement_count(w_c, interval_nm, who);    // measurement wavelengths
  const std::size_t i_cm = i_c - 1;
  const std::size_t r_c = interval_nm - 1;  // interpolated wavelengths per interval
  const Eigen::MatrixXd c_c = lagrange_coefficients_ASTME2022(interval_nm, LagrangeInterval::Boundary);
  const Eigen::MatrixXd c_b = lagrange_coefficients_ASTME2022(interval_nm, LagrangeInterval::Inner);

  // Products S(λ) c̄(λ) at 1 nm; the weight of each measured value accumulates the products of
  // the 1 nm wavelengths whose interpolated value it contributes to.
  const Eigen::MatrixXd P = illuminant_1nm.asDiagonal() * cmfs_1nm;
  Eigen::MatrixXd W(idx(i_c), P.cols());
  for (std::size_t m = 0; m < i_c; ++m) W.row(idx(m)) = P.row(idx(m * interval_nm));

  // First interval: 3-point Lagrange on measurement wavelengths 0, 1, 2.
  for (std::size_t h = 0; h < r_c; ++h)
    for (std::size_t g = 0; g < 3; ++g) W.row(idx(g)) += c_c(idx(h), idx(g)) * P.row(idx(h + 1));
  // Last interval: the same coefficients mirrored on the last three measurement wavelengths.
  const std::size_t w_lif = (i_c - 2) * interval_nm + 1;  // its first interpolated wavelength
  for (std::size_t h = 0; h < r_c; ++h)
    for (std::size_t g = 0; g < 3; ++g)
      W.row(idx(i_cm - g)) += c_c(idx(r_c - h - 1), idx(g)) * P.row(idx(h + w_lif));
  // Inner intervals [m+1, m+2]: 4-point Lagrange on measurement wavelengths m .. m+3.
  for (std::size_t m = 0; m + 3 < i_c; ++m)
    for (std::size_t g = 0; g < r_c; ++g) {
      const std::size_t w_i = interval_nm * (m + 1) + 1 + g;
      for (std::size_t j = 0; j < 4; ++j) W.row(idx(m + j)) += c_b(idx(g), idx(j)) * P.row(idx(w_i));
    }
  // Incomplete last interval: the 1 nm wavelengths past the last measurement wavelength.
  for (std::size_t h = i_cm * interval_nm + 1; h < w_c; ++h) W.row(idx(i_cm)) += P.row(idx(h));
  return W;
}

Eigen::MatrixXd lagrange_interpolation_matrix_ASTME2022(std::size_t count_1nm, std::size_t interval_nm) {
  constexpr const char* who = "lagrange_interpolation_matrix_ASTME2022";
  check_interval(interval_nm, who);
  const std::size_t i_c = measurement_count(count_1nm, interval_nm, who);
  const std::size_t i_cm = i_c - 1;
  const Eigen::MatrixXd c_c = lagrange_coefficients_ASTME2022(interval_nm, LagrangeInterval::Boundary);
  const Eigen::MatrixXd c_b = lagrange_coefficients_ASTME2022(interval_nm, LagrangeInterval::Inner);
  Eigen::MatrixXd L = Eigen::MatrixXd::Zero(idx(count_1nm), idx(i_c));
  for (std::size_t w = 0; w < count_1nm; ++w) {
    const std::size_t m = w / interval_nm;  // interval [m, m+1] holding w
    const std::size_t h = w % interval_nm;  // position inside it
    if (m >= i_cm) {
      L(idx(w), idx(i_cm)) = 1.0;  // the last measurement wavelength and beyond
    } else if (h == 0) {
      L(idx(w), idx(m)) = 1.0;
    } else if (m == 0) {
      for (std::size_t g = 0; g < 3; ++g) L(idx(w), idx(g)) = c_c(idx(h - 1), idx(g));
    } else if (m + 1 == i_cm) {
      for (std::size_t g = 0; g < 3; ++g) L(idx(w), idx(i_cm - g)) = c_c(idx(interval_nm - h - 1), idx(g));
    } else {
      for (std::size_t j = 0; j < 4; ++j) L(idx(w), idx(m - 1 + j)) = c_b(idx(h - 1), idx(j));
    }
  }
  return L;
}

Eigen::MatrixXd interpolation_matrix_ASTME308_20nm_to_10nm(std::size_t count_20nm) {
  if (count_20nm < 3)
    throw InvalidArgument("ASTM E308 20 nm interpolation needs at least three 20 nm values, got " +
                          std::to_string(count_20nm));
  const std::size_t n = count_20nm;
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(idx(2 * n - 1), idx(n));
  for (std::size_t j = 0; j < n; ++j) M(idx(2 * j), idx(j)) = 1.0;
  for (std::size_t j = 0; j + 1 < n; ++j) {
    const Eigen::Index row = idx(2 * j + 1);  // midpoint of [R_j, R_j+1]
    if (j == 0) {
      M(row, 0) = 3.0 / 8.0, M(row, 1) = 6.0 / 8.0, M(row, 2) = -1.0 / 8.0;
    } else if (j + 2 == n) {
      M(row, idx(n - 3)) = -1.0 / 8.0, M(row, idx(n - 2)) = 6.0 / 8.0, M(row, idx(n - 1)) = 3.0 / 8.0;
    } else {
      M(row, idx(j - 1)) = -1.0 / 16.0, M(row, idx(j)) = 9.0 / 16.0;
      M(row, idx(j + 1)) = 9.0 / 16.0, M(row, idx(j + 2)) = -1.0 / 16.0;
    }
  }
  return M;
}

}  // namespace specshade
