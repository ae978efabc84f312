// SPDX-License-Identifier: MIT
// Frequency discretisation of a sea state and its realisations from counter-based random numbers.
#include "seacable/waves/random_sea.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "seacable/waves/dispersion.hpp"
#include "seacable/waves/fourier_synthesis.hpp"

namespace seacable::waves {
namespace {

/// Grid frequencies per bin at least: the draw within a bin then has some room.
constexpr double min_grid_points_per_bin = 8.0;

/// The smallest whole number of seconds >= `seconds` with no prime factor above 5. The FFT synthesis of a
/// record has T_rep / dt points; with a decimal dt that has the prime factors of T_rep and of 1/dt, and a
/// large prime (2721 s = 3 x 907) made FFTW's transform 4x slower than a 5-smooth length. The rounding
/// lengthens T_rep by at most 6 % above 1000 s.
double five_smooth_seconds(double seconds) {
  return static_cast<double>(five_smooth_at_least(static_cast<std::uint64_t>(std::ceil(seconds))));
}

/// The frequency where the cumulative energy from 0 reaches `target`, by bisection on [0, top].
double cumulative_root(const Spectrum& s, double target, double top) {
  double lo = 0.0, hi = top;
  while (hi - lo > 1e-7 * hi) {
    const double mid = 0.5 * (lo + hi);
    (band_energy(s, 0.0, mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double WaveComponents::variance() const {
  double v = 0.0;
  for (const auto& c : components)
    v += 0.5 * c.amplitude * c.amplitude;
  return v;
}

WaveComponents regular_wave(double height, double period, double heading, double phase, double depth,
                            double gravity) {
  if (!(height >= 0.0) || !(period > 0.0))
    throw std::invalid_argument("regular wave: height >= 0, period > 0");
  const double omega = 2.0 * std::numbers::pi / period;
  return {
      {{omega, wave_number(omega, depth, gravity), 0.5 * height, phase, heading}}, period, depth, gravity};
}

std::pair<double, double> energy_band(const Spectrum& spectrum, double tail_fraction) {
  const auto features = spectrum.features();
  if (features.empty()) throw std::invalid_argument("energy_band: the spectrum has no features");
  // 100 x the highest feature: an w^-5 tail holds 1.25e-8 of m0 beyond 100 wp, a table nothing.
  const double top = 100.0 * features.back();
  const double m0 = spectral_moment(spectrum, 0);
  return {cumulative_root(spectrum, tail_fraction * m0, top),
          cumulative_root(spectrum, (1.0 - tail_fraction) * m0, top)};
}

RandomSea::RandomSea(std::shared_ptr<const Spectrum> spectrum, Spreading spreading, double heading,
                     const Discretisation& d, double depth, double gravity)
    : spectrum_(std::move(spectrum)),
      spreading_(std::move(spreading)),
      heading_(heading),
      depth_(depth),
      gravity_(gravity),
      rayleigh_(d.rayleigh_amplitudes) {
  if (d.components < 1 || d.components > 100000)
    throw std::invalid_argument("random sea: the number of components must be in [1, 100000]");
  if (!(d.duration > 0.0)) throw std::invalid_argument("random sea: the duration must be > 0");
  if (!d.omega_min || !d.omega_max) {
    const auto band = energy_band(*spectrum_, d.tail_fraction);
    omega_low_ = band.first;
    omega_high_ = band.second;
  }
  if (d.omega_min) omega_low_ = *d.omega_min;
  if (d.omega_max) omega_high_ = *d.omega_max;
  if (!(omega_low_ > 0.0 && omega_high_ > omega_low_))
    throw std::invalid_argument("random sea: the band needs 0 < omega_min < omega_max");
  const auto n = static_cast<double>(d.components);
  const double bin = (omega_high_ - omega_low_) / n;
  repeat_period_ =
      five_smooth_seconds(std::max(d.duration, min_grid_points_per_bin * 2.0 * std::numbers::pi / bin));
  bin_energy_.resize(d.components);
  for (std::size_t j = 0; j < d.components; ++j) {
    const double lo = omega_low_ + bin * static_cast<double>(j);
    bin_energy_[j] = band_energy(*spectrum_, lo, j + 1 == d.components ? omega_high_ : lo + bin);
  }
}

double RandomSea::band_variance() const {
  double v = 0.0;
  for (double e : bin_energy_)
    v += e;
  return v;
}

WaveComponents RandomSea::realise(const RealisationKey& key) const {
  WaveComponents out{{}, repeat_period_, depth_, gravity_};
  out.components.reserve(bin_energy_.size());
  const double d_omega = 2.0 * std::numbers::pi / repeat_period_;
  const double bin = (omega_high_ - omega_low_) / static_cast<double>(bin_energy_.size());
  for (std::size_t j = 0; j < bin_energy_.size(); ++j) {
    // Each bin has its own counter, so skipping an empty bin shifts no other bin's numbers.
    const auto u = uniforms(key, RandomStream::wave_components, j);
    if (!(bin_energy_[j] > 0.0)) continue;
    const double lo = omega_low_ + bin * static_cast<double>(j);
    const auto first = static_cast<std::int64_t>(std::ceil(lo / d_omega));
    const auto last = std::max(first, static_cast<std::int64_t>(std::ceil((lo + bin) / d_omega)) - 1);
    const auto pick =
        std::min(last, first + static_cast<std::int64_t>(u[0] * static_cast<double>(last - first + 1)));
    const double omega = static_cast<double>(std::max<std::int64_t>(pick, 1)) * d_omega;
    // Rayleigh: a = sqrt(-2 E ln(1 - u)) has E[a^2] = 2 E, the same mean energy as the deterministic a.
    const double amplitude = std::sqrt(2.0 * bin_energy_[j] * (rayleigh_ ? -std::log1p(-u[2]) : 1.0));
    out.components.push_back({omega, wave_number(omega, depth_, gravity_), amplitude,
                              2.0 * std::numbers::pi * u[1], heading_ + spreading_.sample(u[3])});
  }
  return out;
}

}  // namespace seacable::waves
