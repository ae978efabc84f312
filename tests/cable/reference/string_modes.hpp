// SPDX-License-Identifier: MIT
// Reference solution: transverse natural frequencies of a taut string and of its lumped-mass chain.
#pragma once

// Continuous string, length L between fixed ends, tension T, mass m per metre:
//   omega_n = n pi / L sqrt(T / m),   f_n = n / (2 L) sqrt(T / m)   (n = 1, 2, ...),
// S. S. Rao, "Vibration of Continuous Systems", Wiley (2007), the transverse vibration of strings.
// Lumped chain ("beaded string"): N segments of length l = L / N under tension T, the N - 1 interior nodes
// of mass m_node = m l, the end nodes fixed. For small transverse motion
// m_node y_j'' = (T / l) (y_{j+1} - 2 y_j + y_{j-1}), whose modes y_j = sin(j n pi / N) give
//   omega_n = 2 sqrt(T / (l m_node)) sin(n pi / (2 N))   (n = 1 .. N - 1),
// A. P. French, "Vibrations and Waves", Norton (1971), the normal modes of N coupled oscillators. It is
// below omega_n of the string by (n pi / N)^2 / 24 at leading order, the part of a lumped solver's error
// that is discretisation and not solver.
//
// For an elastic line pretensioned between its ends, L is the stretched length and m its mass per
// stretched metre, m = m0 L0 / L, so that m_node is the node mass the solver carries (total mass / N);
// the transverse added mass of the line in water belongs in m as well.

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seacable::reference {

/// omega_n [rad/s] of the continuous string: mode n >= 1, length [m], tension [N], mass per length [kg/m].
[[nodiscard]] inline double string_frequency(int n, double length, double tension, double mass_per_length) {
  if (!(n >= 1 && length > 0.0 && tension > 0.0 && mass_per_length > 0.0))
    throw std::domain_error("string_frequency: need n >= 1 and L, T, m > 0");
  return n * std::numbers::pi / length * std::sqrt(tension / mass_per_length);
}

/// omega_n [rad/s] of the lumped chain of `segments` = N >= 2 segments: mode 1 <= n <= N - 1.
[[nodiscard]] inline double chain_frequency(int n, int segments, double length, double tension,
                                            double mass_per_length) {
  if (!(segments >= 2 && n >= 1 && n < segments && length > 0.0 && tension > 0.0 && mass_per_length > 0.0))
    throw std::domain_error("chain_frequency: need N >= 2, 1 <= n < N and L, T, m > 0");
  const double l = length / segments, node_mass = mass_per_length * l;
  return 2.0 * std::sqrt(tension / (l * node_mass)) * std::sin(n * std::numbers::pi / (2.0 * segments));
}

}  // namespace seacable::reference
