// SPDX-License-Identifier: MIT
// The one-sided wave elevation spectrum S(omega) and what is computed from any spectrum: moments and periods.
#pragma once

#include <optional>
#include <utility>
#include <vector>

namespace seacable::waves {

/// A one-sided spectral density of the free-surface elevation, S(omega) [m^2 s/rad] for omega [rad/s] > 0,
/// so that the elevation variance is m0 = integral of S over (0, inf).
class Spectrum {
 public:
  virtual ~Spectrum() = default;
  /// S(omega) [m^2 s/rad]; 0 for omega <= 0.
  [[nodiscard]] virtual double density(double omega) const = 0;
  /// Frequencies where the density changes character (peaks, table nodes) [rad/s], ascending. Quadrature
  /// splits its intervals there, so that a narrow peak is never stepped over.
  [[nodiscard]] virtual std::vector<double> features() const = 0;
  /// energy_band (random_sea.hpp) where the spectrum knows its cumulative energy in its tails in closed
  /// form [rad/s]; none otherwise.
  [[nodiscard]] virtual std::optional<std::pair<double, double>> band_in_closed_form(
      double /*tail_fraction*/) const {
    return std::nullopt;
  }
};

/// m_n = integral of omega^n S(omega) over (0, inf) [m^2 (rad/s)^n], by adaptive Gauss-Kronrod quadrature
/// split at the spectrum's features; relative accuracy about 1e-10. n in [0, 3] (higher moments of an
/// omega^-5 tail diverge).
[[nodiscard]] double spectral_moment(const Spectrum& spectrum, int n);

/// The integral of S over [omega_low, omega_high] [m^2].
[[nodiscard]] double band_energy(const Spectrum& spectrum, double omega_low, double omega_high);

/// Sea-state parameters of a spectrum, from its moments.
struct SpectralParameters {
  double hm0 = 0.0;  ///< m: 4 sqrt(m0), the spectral significant wave height
  double tp = 0.0;   ///< s: 2 pi / (frequency of the largest density)
  double tz = 0.0;   ///< s: mean zero-upcrossing period 2 pi sqrt(m0 / m2)
  double t1 = 0.0;   ///< s: mean (centroid) period 2 pi m0 / m1
};

[[nodiscard]] SpectralParameters spectral_parameters(const Spectrum& spectrum);

}  // namespace seacable::waves
