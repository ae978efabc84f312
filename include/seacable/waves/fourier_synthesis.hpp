// SPDX-License-Identifier: MIT
// Whole time series of a sum of harmonics on the repeat-period grid, by one inverse real FFT (FFTW).
#pragma once

#include <complex>
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

#include "seacable/waves/wave_components.hpp"

namespace seacable::waves {

/// The smallest whole number >= n with no prime factor above 5: FFTW's transforms of such lengths are
/// fast, and a large prime factor (27 210 = 2 3 5 907 points) made one 4x slower.
[[nodiscard]] std::uint64_t five_smooth_at_least(std::uint64_t n);

/// Synthesises x(n dt) = sum_j Re{c_j exp(i omega_j n dt)}, n = 0 .. count-1, for frequencies that are whole
/// multiples of 2 pi / repeat_period, with one c2r FFT of N = repeat_period / dt points: O(N log N)
/// instead of O(N * components). The plan is made once (FFTW_ESTIMATE, so the same on every run, and
/// under a lock, since FFTW's planner is not thread-safe); each thread uses its own synthesiser.
class FourierSynthesiser {
 public:
  /// repeat_period / dt must be a whole number (within 1e-9) of at least 2; throws std::invalid_argument.
  FourierSynthesiser(double repeat_period, double dt);
  ~FourierSynthesiser();
  FourierSynthesiser(const FourierSynthesiser&) = delete;
  FourierSynthesiser& operator=(const FourierSynthesiser&) = delete;

  [[nodiscard]] std::size_t period_samples() const { return n_; }
  /// Writes out.size() samples (at most period_samples() + 1; they wrap after one period). Every omega must
  /// lie strictly between 0 and the Nyquist frequency pi / dt, on the grid; throws std::invalid_argument.
  void synthesise(std::span<const double> omega, std::span<const std::complex<double>> coefficient,
                  std::span<double> out);

 private:
  struct Plan;
  double repeat_period_, dt_;
  std::size_t n_;
  std::unique_ptr<Plan> plan_;
};

/// The elevation at (x, y) sampled at dt from t = 0, count samples.
[[nodiscard]] std::vector<double> elevation_series(const WaveComponents& sea, double x, double y, double dt,
                                                   std::size_t count);

}  // namespace seacable::waves
