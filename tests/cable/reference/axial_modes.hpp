// SPDX-License-Identifier: MIT
// Reference solution: axial natural frequencies of a hanging elastic line, fixed at the top, end mass below.
#pragma once

// The line is a uniform bar of length L, mass m per metre and stiffness EA, its top held fixed and a
// mass M_end = M + Ma (payload and its added mass in the axial direction) at its lower end. The axial
// displacement u = sin(k y), y measured down from the top, with the end condition
// EA u'(L) = M_end omega^2 u(L) and omega = k sqrt(EA / m), gives the frequency equation
//   beta tan(beta) = m L / M_end,   omega_n = beta_n sqrt(EA / m) / L,
// S. S. Rao, "Vibration of Continuous Systems", Wiley (2007), the longitudinal vibration of a bar fixed at
// one end and carrying a mass at the other. Gravity only prestrains a linear line and leaves the
// frequencies unchanged. beta_n lies in ((n - 1) pi, (n - 1/2) pi).

#include <boost/math/tools/roots.hpp>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace seacable::reference {

/// The first `count` roots beta_n of beta tan(beta) = mass_ratio (mass_ratio = m L / M_end > 0; +infinity
/// for no end mass, which gives (n - 1/2) pi), each to full double precision.
[[nodiscard]] inline std::vector<double> axial_roots(double mass_ratio, int count) {
  if (!(mass_ratio > 0.0) || count < 0) throw std::domain_error("axial_roots: need mass_ratio > 0");
  const double pi = std::numbers::pi;
  std::vector<double> roots;
  for (int n = 1; n <= count; ++n) {
    const double lo = (n - 1) * pi, hi = (n - 0.5) * pi;
    if (std::isinf(mass_ratio)) {
      roots.push_back(hi);
      continue;
    }
    // beta sin(beta) - ratio cos(beta): smooth, and of opposite signs at the ends of the interval.
    const auto f = [mass_ratio](double b) { return b * std::sin(b) - mass_ratio * std::cos(b); };
    std::uintmax_t iterations = 200;
    const auto [a, b] =
        boost::math::tools::toms748_solve(f, lo, hi, boost::math::tools::eps_tolerance<double>(), iterations);
    roots.push_back(0.5 * (a + b));
  }
  return roots;
}

/// The first `count` axial natural frequencies [rad/s] of the hanging line: length [m] > 0, mass per
/// length [kg/m] > 0, ea [N] > 0, end_mass = M + Ma [kg] >= 0 (0: a free end).
[[nodiscard]] inline std::vector<double> axial_frequencies(double length, double mass_per_length, double ea,
                                                           double end_mass, int count) {
  if (!(length > 0.0 && mass_per_length > 0.0 && ea > 0.0 && end_mass >= 0.0))
    throw std::domain_error("axial_frequencies: need L, m, EA > 0 and end mass >= 0");
  const double ratio =
      end_mass > 0.0 ? mass_per_length * length / end_mass : std::numeric_limits<double>::infinity();
  std::vector<double> omega = axial_roots(ratio, count);
  for (double& b : omega)
    b *= std::sqrt(ea / mass_per_length) / length;
  return omega;
}

}  // namespace seacable::reference
