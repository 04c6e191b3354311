#include "report/nice_numbers.hpp"

#include <cmath>

namespace specshade {

double nice_number(double x, bool round) {
  const double exponent = std::floor(std::log10(x));
  const double fraction = x / std::pow(10.0, exponent);
  double nice = 10.0;
  if (round) {
    if (fraction < 1.5) nice = 1.0;
    else if (fraction < 3.0) nice = 2.0;
    else if (fraction < 7.0) nice = 5.0;
  } else {
    if (fraction <= 1.0) nice = 1.0;
    else if (fraction <= 2.0) nice = 2.0;
    else if (fraction <= 5.0) nice = 5.0;
  }
  return nice * std::pow(10.0, exponent);
}

std::vector<double> nice_ticks_from_zero(double max_value, int target) {
  const double step = nice_number(max_value / static_cast<double>(target - 1), true);
  std::vector<double> ticks;
  for (double k = 0; k * step <= max_value * (1 + 1e-9) && ticks.size() < 100; k += 1.0) ticks.push_back(k * step);
  return ticks;
}

}  // namespace specshade
