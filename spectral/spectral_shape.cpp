#include "spectral/spectral_shape.hpp"

#include <cmath>
#include <fmt/format.h>

#include "spectral/errors.hpp"

namespace specshade {

void SpectralShape::validate() const {
  if (!std::isfinite(start_nm) || !std::isfinite(end_nm) || !std::isfinite(interval_nm))
    throw InvalidArgument("spectral shape: non-finite bound or interval");
  if (!(interval_nm > 0.0)) throw InvalidArgument("spectral shape: interval must be > 0 nm, got " + std::to_string(interval_nm));
  if (end_nm < start_nm) throw InvalidArgument("spectral shape: end " + std::to_string(end_nm) + " nm is below start " + std::to_string(start_nm) + " nm");
  const double steps = (end_nm - start_nm) / interval_nm;
  if (std::abs(steps - std::round(steps)) > 1e-9 * std::max(1.0, steps))
    throw InvalidArgument("spectral shape: interval " + std::to_string(interval_nm) + " nm does not divide " + to_string());
}

std::size_t SpectralShape::size() const {
  return static_cast<std::size_t>(std::llround((end_nm - start_nm) / interval_nm)) + 1;
}

std::vector<double> SpectralShape::wavelengths_nm() const {
  std::vector<double> w(size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = wavelength_nm(i);
  return w;
}

std::string SpectralShape::to_string() const {
  return fmt::format("{:g}-{:g} nm, {:g} nm", start_nm, end_nm, interval_nm);
}

}  // namespace specshade
