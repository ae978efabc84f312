// SPDX-License-Identifier: MIT
// Random realisations: ensemble variance, periodogram, reproducibility across threads, independence.
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <memory>
#include <numbers>
#include <numeric>

#include "seacable/waves/airy_waves.hpp"
#include "seacable/waves/fourier_synthesis.hpp"
#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable::waves;

namespace {

RandomSea jonswap_sea(bool rayleigh, double duration = 10800.0, std::size_t components = 200) {
  Discretisation d;
  d.components = components;
  d.duration = duration;
  d.rayleigh_amplitudes = rayleigh;
  return RandomSea(std::make_shared<Jonswap>(2.5, 9.0, 3.3), Spreading(), 0.3, d, 150.0, 9.81);
}

/// sum of a^4 over the components (the same in every realisation with deterministic amplitudes).
double sum_a4(const WaveComponents& w) {
  double s = 0.0;
  for (const auto& c : w.components)
    s += std::pow(c.amplitude, 4);
  return s;
}

}  // namespace

TEST_CASE("the ensemble variance of the elevation converges to m0", "[waves][realisation]") {
  const bool rayleigh = GENERATE(false, true);
  const auto sea = jonswap_sea(rayleigh);
  const double m0 = sea.band_variance();
  // The band keeps all but 2 x 0.1 % of the spectrum's m0.
  CHECK_THAT(m0, WithinRel(spectral_moment(sea.spectrum(), 0), 2.5e-3));
  constexpr std::size_t realisations = 4000;
  double sum = 0.0;
  for (std::size_t r = 0; r < realisations; ++r) {
    const auto w = sea.realise({7, 0, r, 0});
    const AiryWaves field(w);
    const double eta = field.elevation(12.0, -3.0, 1234.5);
    sum += eta * eta;
  }
  const double variance = sum / realisations;
  // Standard error of the mean of eta^2: sqrt(Var(eta^2) / R). For a sum of N independent random-phase
  // cosines with fixed amplitudes, E[eta^4] = 3 m0^2 - 3/8 sum a^4, so Var(eta^2) = 2 m0^2 - 3/8 sum a^4;
  // with Rayleigh amplitudes each component is Gaussian and Var(eta^2) = 2 m0^2. Accept 4 standard errors
  // (a false failure once in 16000 runs; the seed is fixed, so the test is deterministic).
  const double var_eta2 = 2.0 * m0 * m0 - (rayleigh ? 0.0 : 0.375 * sum_a4(sea.realise({7, 0, 0, 0})));
  const double standard_error = std::sqrt(var_eta2 / realisations);
  INFO("variance " << variance << " vs m0 " << m0 << ", standard error " << standard_error);
  CHECK_THAT(variance, WithinAbs(m0, 4.0 * standard_error));
}

TEST_CASE("the periodogram of a record matches the spectrum band by band", "[waves][realisation]") {
  // One repeat period sampled at dt: the DFT at grid frequency m is exactly (N/2) a e^{i phase} for a
  // component there, so the energy in a group of discretisation bins equals the spectrum's integral over
  // them, to rounding.
  const double duration = 2048.0, dt = 0.5;
  const auto sea = jonswap_sea(false, duration, 64);
  const auto w = sea.realise({3, 1, 2, 0});
  REQUIRE(w.repeat_period == duration);
  const auto record = elevation_series(w, 0.0, 0.0, dt, static_cast<std::size_t>(duration / dt));
  const std::size_t n = record.size();
  const double d_omega = 2.0 * std::numbers::pi / duration;
  const double bin = (sea.omega_high() - sea.omega_low()) / 64.0;
  for (std::size_t group = 0; group < 8; ++group) {
    const double lo = sea.omega_low() + bin * 8.0 * static_cast<double>(group), hi = lo + 8.0 * bin;
    double periodogram_energy = 0.0;
    for (auto m = static_cast<std::size_t>(std::ceil(lo / d_omega)); static_cast<double>(m) * d_omega < hi;
         ++m) {
      std::complex<double> x = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        x += record[i] * std::polar(1.0, -static_cast<double>(m) * d_omega * dt * static_cast<double>(i));
      periodogram_energy += 2.0 * std::norm(x) / static_cast<double>(n * n);
    }
    INFO("band " << lo << " to " << hi << " rad/s");
    CHECK_THAT(periodogram_energy, WithinRel(band_energy(sea.spectrum(), lo, hi), 1e-8));
  }
}

TEST_CASE("FFT synthesis equals the direct sum of the components", "[waves][realisation]") {
  const auto w = jonswap_sea(true, 600.0, 100).realise({1, 2, 3, 0});
  const AiryWaves field(w);
  const auto record = elevation_series(w, 40.0, -25.0, 0.1, 6001);
  for (std::size_t i : {0u, 1u, 777u, 4321u, 6000u})
    CHECK_THAT(record[i], WithinAbs(field.elevation(40.0, -25.0, 0.1 * static_cast<double>(i)), 1e-11));
  CHECK_THROWS_AS(FourierSynthesiser(600.0, 0.07), std::invalid_argument);  // 600 / 0.07 is not whole
}

TEST_CASE("the record does not repeat within the duration", "[waves][realisation]") {
  const auto sea = jonswap_sea(false, 10800.0);
  CHECK(sea.repeat_period() >= 10800.0);
  const auto w = sea.realise({1, 0, 0, 0});
  const double d_omega = 2.0 * std::numbers::pi / sea.repeat_period();
  std::size_t common =
      0;  // greatest common divisor of the grid indices: the record's true period is T_rep / gcd
  for (const auto& c : w.components)
    common = std::gcd(common, static_cast<std::size_t>(std::llround(c.omega / d_omega)));
  CHECK(common == 1);
}

TEST_CASE("the repeat period is the shortest 5-smooth whole number of seconds that is long enough",
          "[waves][realisation]") {
  // 5-smooth: 2^a 3^b 5^c, so that the FFT length T_rep / dt is fast for decimal dt. 10800 s already is;
  // 601 s becomes 625 s (5^4); the 200-bin band of a Tp 9 s sea needs 8 grid frequencies per bin, 2721 s
  // (3 x 907), which becomes 2880 s (2^6 3^2 5). Brute force is the reference.
  const auto smooth = [](std::uint64_t n) {
    for (std::uint64_t p : {2u, 3u, 5u})
      while (n % p == 0)
        n /= p;
    return n == 1;
  };
  for (const double duration : {600.0, 601.0, 1000.5, 3000.0, 10800.0}) {
    const auto sea = jonswap_sea(false, duration);
    const double bin = (sea.omega_high() - sea.omega_low()) / 200.0;
    const double needed = std::ceil(std::max(duration, 8.0 * 2.0 * std::numbers::pi / bin));
    auto expected = static_cast<std::uint64_t>(needed);
    while (!smooth(expected))
      ++expected;
    INFO("duration " << duration << " s, needed " << needed << " s");
    CHECK(sea.repeat_period() == static_cast<double>(expected));
    CHECK(sea.repeat_period() <= 1.06 * needed);
  }
  Discretisation d;
  d.duration = 601.0;
  d.omega_min = 0.5, d.omega_max = 0.6;  // one bin per component, 8 grid points need only 503 s
  d.components = 1;
  CHECK(
      RandomSea(std::make_shared<Jonswap>(2.5, 9.0, 3.3), Spreading(), 0.0, d, 150.0, 9.81).repeat_period() ==
      625.0);
}

TEST_CASE("a realisation is bit-identical whatever the number of threads", "[waves][realisation]") {
  const auto sea = jonswap_sea(true, 1200.0);
  constexpr int runs = 16;
  const auto compute = [&](int threads) {
    std::vector<std::vector<double>> out(runs);
#pragma omp parallel for num_threads(threads) schedule(dynamic)
    for (int r = 0; r < runs; ++r) {
      const auto w = sea.realise({42, 3, static_cast<std::uint64_t>(r), 0});
      auto series = elevation_series(w, 5.0, 5.0, 0.1, 12001);
      const AiryWaves field(w);
      const auto m = field.at({5.0, 5.0, -10.0}, 100.0);
      series.push_back(m.velocity.x());
      series.push_back(m.acceleration.z());
      out[static_cast<std::size_t>(r)] = std::move(series);
    }
    return out;
  };
  const auto one = compute(1), two = compute(2), again = compute(2);
  for (int r = 0; r < runs; ++r) {
    const auto& a = one[static_cast<std::size_t>(r)];
    const auto& b = two[static_cast<std::size_t>(r)];
    REQUIRE(a.size() == b.size());
    CHECK(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
    CHECK(std::memcmp(a.data(), again[static_cast<std::size_t>(r)].data(), a.size() * sizeof(double)) == 0);
  }
}

TEST_CASE("different realisations are uncorrelated; designs share seas unless decorrelated",
          "[waves][realisation]") {
  const auto sea = jonswap_sea(false);
  constexpr std::size_t pairs = 4000;
  double sxy = 0.0, sxx = 0.0, syy = 0.0;
  for (std::size_t r = 0; r < pairs; ++r) {
    const double x = AiryWaves(sea.realise({9, 0, 2 * r, 0})).elevation(0.0, 0.0, 500.0);
    const double y = AiryWaves(sea.realise({9, 0, 2 * r + 1, 0})).elevation(0.0, 0.0, 500.0);
    sxy += x * y, sxx += x * x, syy += y * y;
  }
  // Under independence the sample correlation of R pairs (known zero mean) has standard deviation
  // 1/sqrt(R) to first order; accept 4 of them.
  CHECK(std::abs(sxy / std::sqrt(sxx * syy)) < 4.0 / std::sqrt(static_cast<double>(pairs)));

  const auto base = sea.realise({9, 0, 5, 0});
  const auto same = sea.realise({9, 0, 5, 0});
  const auto other_design = sea.realise({9, 0, 5, 3});
  CHECK(base.components.front().phase == same.components.front().phase);
  CHECK(base.components.front().phase != other_design.components.front().phase);
}

TEST_CASE("a spread sea draws its component directions from D", "[waves][realisation]") {
  Discretisation d;
  d.components = 4000;
  d.duration = 20000.0;
  const Spreading spreading(SpreadingKind::cos_2s, 4.0);
  const RandomSea sea(std::make_shared<Jonswap>(2.0, 8.0), spreading, 1.0, d, 100.0, 9.81);
  const auto w = sea.realise({5, 0, 0, 0});
  // E[cos a] under D by quadrature; the sample mean over N independent draws has standard error
  // sqrt(Var(cos a) / N). Accept 4 of them.
  double mean = 0.0, second = 0.0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const double a = -std::numbers::pi + (i + 0.5) * 2.0 * std::numbers::pi / n;
    const double p = spreading.density(a) * 2.0 * std::numbers::pi / n;
    mean += p * std::cos(a), second += p * std::cos(a) * std::cos(a);
  }
  CHECK_THAT(mean, WithinRel(4.0 / 5.0, 1e-6));  // the closed form s / (s + 1) for cos-2s
  double sample = 0.0, sine = 0.0;
  for (const auto& c : w.components)
    sample += std::cos(c.heading - 1.0), sine += std::sin(c.heading - 1.0);
  const double count = static_cast<double>(w.components.size());
  const double standard_error = std::sqrt((second - mean * mean) / count);
  CHECK_THAT(sample / count, WithinAbs(mean, 4.0 * standard_error));
  CHECK_THAT(sine / count,
             WithinAbs(0.0, 4.0 * std::sqrt((1.0 - second) / count)));  // symmetric about the mean
}
