// SPDX-License-Identifier: MIT
// A sea state ready to be realised: spectrum, spreading and frequency discretisation, then one realisation
// per key by random phases (and optionally Rayleigh amplitudes).
#pragma once

#include <memory>
#include <optional>

#include "seacable/waves/random_stream.hpp"
#include "seacable/waves/spectrum.hpp"
#include "seacable/waves/spreading.hpp"
#include "seacable/waves/wave_components.hpp"

namespace seacable::waves {

/// How a spectrum is cut into components.
struct Discretisation {
  /// Number of components N in [1, 100000]. Kinematics cost is proportional to N; 200 resolves a
  /// JONSWAP peak of gamma 3.3 with about 5 components per peak width.
  std::size_t components = 200;
  /// s: the record must not repeat within this time (the simulated duration, ramp included).
  double duration = 10800.0;
  /// rad/s: the band [omega_min, omega_max]; none = the band holding all but `tail_fraction` of m0 at
  /// each end.
  std::optional<double> omega_min, omega_max;
  double tail_fraction = 1e-3;  ///< -: energy left out below and above the automatic band, each
  /// Rayleigh-distributed amplitudes (a random sea in the strict sense) instead of deterministic ones
  /// (a = sqrt(2 S dw), the usual choice: the variance of every realisation is then exactly m0 of the band).
  bool rayleigh_amplitudes = false;
};

/// The band is cut into N equal bins; bin j gets one component at a frequency drawn uniformly among the
/// multiples of d_omega = 2 pi / T_rep inside the bin, with the whole energy of the bin (its integral of
/// S, so that the band's m0 is kept exactly), a uniform random phase and, for a spread sea, a direction
/// drawn from D. T_rep is the duration rounded up to whole seconds with no prime factor above 5 (so that the
/// FFT length T_rep / dt of a decimal dt is fast), or longer if needed to give every bin at least 8 grid
/// frequencies: the record repeats only after T_rep, and the randomised frequencies
/// break the 2 pi / bin-width period of equal spacing.
class RandomSea {
 public:
  /// heading [rad]: mean direction of travel; depth [m] > 0 or +infinity; gravity [m/s^2]. Computes the
  /// band and the bin energies (quadrature, about 1 ms); throws std::invalid_argument for bad settings.
  RandomSea(std::shared_ptr<const Spectrum> spectrum, Spreading spreading, double heading,
            const Discretisation& discretisation, double depth, double gravity);

  /// The components of realisation `key`. Cost O(N), no quadrature: bin energies are computed once.
  [[nodiscard]] WaveComponents realise(const RealisationKey& key) const;

  [[nodiscard]] double omega_low() const { return omega_low_; }
  [[nodiscard]] double omega_high() const { return omega_high_; }
  [[nodiscard]] double repeat_period() const { return repeat_period_; }
  /// m0 of the band [m^2]: the expected variance of a realisation.
  [[nodiscard]] double band_variance() const;
  [[nodiscard]] const Spectrum& spectrum() const { return *spectrum_; }

 private:
  std::shared_ptr<const Spectrum> spectrum_;
  Spreading spreading_;
  double heading_, depth_, gravity_;
  bool rayleigh_;
  double omega_low_ = 0.0, omega_high_ = 0.0, repeat_period_ = 0.0;
  std::vector<double> bin_energy_;  // m^2: integral of S over each bin
};

/// The automatic band of a spectrum: [omega where the cumulative m0 reaches `tail_fraction` m0, omega
/// where it reaches (1 - tail_fraction) m0] [rad/s].
[[nodiscard]] std::pair<double, double> energy_band(const Spectrum& spectrum, double tail_fraction);

}  // namespace seacable::waves
