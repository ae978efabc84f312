// SPDX-License-Identifier: MIT
// Linear dispersion relation solved by Newton's method.
#include "seacable/waves/dispersion.hpp"

#include <cmath>
#include <stdexcept>

namespace seacable::waves {

double wave_number(double omega, double depth, double gravity) {
  if (!(omega > 0.0) || !(depth > 0.0))
    throw std::invalid_argument("wave_number: omega and depth must be > 0");
  const double k0 = omega * omega / gravity;
  if (std::isinf(depth) || k0 * depth > 40.0) return k0;  // tanh(k h) = 1 to double precision
  // Solve x tanh x = y for x = k h, y = k0 h. Fenton & McKee (1990): x ~ y / tanh(y^(3/4))^(2/3), within 2 %.
  const double y = k0 * depth;
  double x = y / std::pow(std::tanh(std::pow(y, 0.75)), 2.0 / 3.0);
  for (int i = 0; i < 50; ++i) {
    const double t = std::tanh(x);
    const double f = x * t - y;
    const double dx = f / (t + x * (1.0 - t * t));
    x -= dx;
    if (std::abs(dx) <= 1e-15 * x) break;
  }
  return x / depth;
}

}  // namespace seacable::waves
