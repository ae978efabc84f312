// SPDX-License-Identifier: MIT
// Harmonic and stochastic equivalent linearisation of quadratic drag.
#include "seacable/frequency/drag_linearisation.hpp"

#include <cmath>
#include <numbers>

namespace seacable::frequency {

double harmonic_drag_damping(double mean, double amplitude) {
  constexpr double pi = std::numbers::pi;
  if (!(amplitude > 1e-12 * (1.0 + std::abs(mean)))) return 2.0 * std::abs(mean);
  if (mean == 0.0) return 8.0 * amplitude / (3.0 * pi);
  // The midpoint rule on a periodic integrand: its only error comes from the kinks of |w| w where w
  // changes sign (second derivative jumps), O(1 / n^3) in b1; 256 points leave about 1e-8 of it.
  constexpr int n = 256;
  double b1 = 0.0;
  for (int j = 0; j < n; ++j) {
    const double theta = 2.0 * pi * (j + 0.5) / n, c = std::cos(theta);
    const double w = mean + amplitude * c;
    b1 += std::abs(w) * w * c;
  }
  b1 *= 2.0 / n;  // (1 / pi) int_0^2pi f cos = (2 / n) sum
  return b1 / amplitude;
}

double stochastic_drag_damping(double mean, double sigma) {
  if (!(sigma > 1e-12 * (1.0 + std::abs(mean)))) return 2.0 * std::abs(mean);
  const double r = mean / (sigma * std::numbers::sqrt2);
  return 2.0 * (sigma * std::sqrt(2.0 / std::numbers::pi) * std::exp(-r * r) + mean * std::erf(r));
}

}  // namespace seacable::frequency
