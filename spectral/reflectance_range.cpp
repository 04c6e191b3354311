#include "spectral/reflectance_range.hpp"

#include <sstream>

namespace specshade {

namespace {

// The most extreme value beyond a bound over all columns, and how many columns pass it.
struct Excursion {
  double value = 0;
  Eigen::Index row = -1, column = -1;
  std::size_t columns = 0;
};

std::string describe(const char* which, const char* extreme, const Excursion& e, const std::vector<double>& wavelengths_nm,
                     const std::vector<std::string>& labels) {
  std::ostringstream text;
  text.precision(4);
  text << "values " << which << " (" << extreme << " " << e.value;
  const std::string& label = labels[static_cast<std::size_t>(e.column)];
  if (!label.empty()) text << " in column '" << label << "'";
  text << " at " << wavelengths_nm[static_cast<std::size_t>(e.row)] << " nm";
  if (labels.size() > 1) text << "; " << e.columns << " of " << labels.size() << " columns";
  text << ")";
  return text.str();
}

// values: one row per wavelength, one column per label.
std::string range_warning(const Eigen::Ref<const Eigen::MatrixXd>& values, const std::vector<double>& wavelengths_nm,
                          const std::vector<std::string>& labels) {
  Excursion above, below;
  for (Eigen::Index c = 0; c < values.cols(); ++c) {
    bool column_above = false, column_below = false;
    for (Eigen::Index r = 0; r < values.rows(); ++r) {
      const double x = values(r, c);
      if (x > 1.0) {
        column_above = true;
        if (above.row < 0 || x > above.value) above = {x, r, c, above.columns};
      } else if (x < 0.0) {
        column_below = true;
        if (below.row < 0 || x < below.value) below = {x, r, c, below.columns};
      }
    }
    above.columns += column_above ? 1 : 0;
    below.columns += column_below ? 1 : 0;
  }
  std::string warning;
  if (above.columns > 0) warning = describe("above 1", "max", above, wavelengths_nm, labels);
  if (below.columns > 0)
    warning.append(warning.empty() ? "" : "; ").append(describe("below 0", "min", below, wavelengths_nm, labels));
  return warning;
}

}  // namespace

std::string reflectance_range_warning(const MultiSpectralDistributions& reflectances) {
  return range_warning(reflectances.values(), reflectances.wavelengths_nm(), reflectances.labels());
}

std::string reflectance_range_warning(const SpectralDistribution& reflectance) {
  const Eigen::Map<const Eigen::VectorXd> values(reflectance.values().data(), static_cast<Eigen::Index>(reflectance.size()));
  return range_warning(values, reflectance.wavelengths_nm(), {std::string()});
}

bool looks_like_percent(const MultiSpectralDistributions& reflectances) {
  if (reflectances.values().size() == 0) return false;
  const double largest = reflectances.values().maxCoeff();
  return largest > 2.0 && largest <= 150.0;
}

}  // namespace specshade
