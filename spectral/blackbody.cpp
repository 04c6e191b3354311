#include "spectral/blackbody.hpp"

#include <cmath>

#include "spectral/errors.hpp"

namespace specshade {

double planck_law(double wavelength_nm, double temperature_K, double c2_mK) {
  if (!(temperature_K > 0.0) || !(wavelength_nm > 0.0)) return 0.0;
  const double wavelength_m = wavelength_nm * 1e-9;
  const double exponent = c2_mK / (wavelength_m * temperature_K);
  if (exponent > 700.0) return 0.0;  // exp overflows; the radiance is below 1e-290
  // L = c1L / λ⁵ / (exp(c2 / λT) − 1), per metre of wavelength; ×1e-9 per nm.
  return kPlanckC1L_Wm2 / std::pow(wavelength_m, 5) / std::expm1(exponent) * 1e-9;
}

SpectralDistribution sd_blackbody(double temperature_K, const SpectralShape& shape, double c2_mK) {
  if (!(temperature_K > 0.0) || !std::isfinite(temperature_K))
    throw InvalidArgument("blackbody: temperature must be a finite number of kelvin > 0, got " + std::to_string(temperature_K));
  shape.validate();
  const double at_560 = planck_law(560.0, temperature_K, c2_mK);
  if (!(at_560 > 0.0)) throw InvalidArgument("blackbody: temperature " + std::to_string(temperature_K) + " K too low");
  auto w = shape.wavelengths_nm();
  std::vector<double> v(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) v[i] = 100.0 * planck_law(w[i], temperature_K, c2_mK) / at_560;
  return SpectralDistribution(std::move(w), std::move(v), "blackbody " + std::to_string(temperature_K) + " K",
                              Interpolation::Sprague);
}

SpectralDistribution sd_CIE_illuminant_A(const SpectralShape& shape) {
  shape.validate();
  auto w = shape.wavelengths_nm();
  std::vector<double> v(w.size());
  const double c = 1.435e7 / 2848.0;  // c2 (in nm·K, the 1931 value) over 2848 K
  for (std::size_t i = 0; i < w.size(); ++i)
    v[i] = 100.0 * std::pow(560.0 / w[i], 5) * std::expm1(c / 560.0) / std::expm1(c / w[i]);  // eq. (1)
  return SpectralDistribution(std::move(w), std::move(v), "A", Interpolation::Sprague);
}

}  // namespace specshade
