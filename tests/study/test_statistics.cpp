// SPDX-License-Identifier: MIT
// The per-case estimators on samples from known distributions, with tolerances derived from the sample size.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <complex>
#include <cstdint>
#include <limits>
#include <numbers>
#include <vector>

#include "seacable/study/statistics.hpp"
#include "seacable/waves/random_stream.hpp"

namespace {

using seacable::study::fit_gumbel;
using seacable::study::gumbel_extremes;
using seacable::study::gumbel_quantile;
using seacable::study::rayleigh_mpm;
using seacable::study::summarise;
using seacable::study::zero_crossing_period;

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinity = std::numeric_limits<double>::infinity();

// Asymptotic covariance of the Gumbel maximum-likelihood estimators, times n / beta^2: the inverse of the
// Fisher information I = [[1, -(1-g)], [-(1-g), (1-g)^2 + pi^2/6]] / beta^2 (g = Euler's gamma), i.e.
// Var(mu) = 1 + 6 (1-g)^2 / pi^2, Var(beta) = 6 / pi^2, Cov = 6 (1-g) / pi^2. Derived here from the
// log-likelihood; the same values are in Johnson, Kotz & Balakrishnan, Continuous Univariate Distributions
// vol. 2 (2nd ed. 1995), ch. 22, and were checked by 300 scipy gumbel_r.fit repetitions at n = 2000
// (1.135, 0.591, 0.293 against 1.109, 0.608, 0.257).
constexpr double one_minus_gamma = 1.0 - std::numbers::egamma;
constexpr double var_location =
    1.0 + 6.0 * one_minus_gamma * one_minus_gamma / (std::numbers::pi * std::numbers::pi);
constexpr double var_scale = 6.0 / (std::numbers::pi * std::numbers::pi);
constexpr double cov_location_scale = 6.0 * one_minus_gamma / (std::numbers::pi * std::numbers::pi);

// Standard errors of a sample of n: a statistic is expected within this many of its true value.
constexpr double n_standard_errors = 4.0;

// Uniforms in (0, 1) from the repo's counter-based stream, so that every sample here is reproducible.
class Uniforms {
 public:
  explicit Uniforms(std::uint64_t seed, std::uint64_t experiment = 0) : key_{seed, experiment, 0, 0} {}
  double next() {
    if (used_ == 4) {
      block_ = seacable::waves::uniforms(key_, seacable::waves::RandomStream::wave_components, index_++);
      used_ = 0;
    }
    return block_[used_++] + 0x1.0p-54;  // off zero, so that logarithms stay finite
  }

 private:
  seacable::waves::RealisationKey key_;
  std::uint64_t index_ = 0;
  std::array<double, 4> block_{};
  int used_ = 4;
};

std::vector<double> gumbel_sample(Uniforms& u, double mu, double beta, std::size_t n) {
  std::vector<double> x(n);
  for (double& xi : x)
    xi = mu - beta * std::log(-std::log(u.next()));
  return x;
}

std::vector<double> normal_sample(Uniforms& u, double mean, double sigma, std::size_t n) {
  std::vector<double> x(n);
  for (double& xi : x)  // Box-Muller, one value per pair
    xi = mean + sigma * std::sqrt(-2.0 * std::log(u.next())) * std::cos(2.0 * std::numbers::pi * u.next());
  return x;
}

}  // namespace

TEST_CASE("summarise: percentiles match numpy's type 7 exactly on a hand sample", "[study][statistics]") {
  const std::vector<double> x = {3, 1, 4, 1, 5, 9, 2, 6};  // sorted 1 1 2 3 4 5 6 9, virtual index p * 7
  const std::vector<double> levels = {0, 12.5, 25, 50, 62.5, 75, 90, 100};
  const auto s = summarise(x, levels);
  CHECK(s.count == 8);
  CHECK(s.mean == 3.875);
  CHECK(s.min == 1.0);
  CHECK(s.max == 9.0);
  CHECK_THAT(s.std, Catch::Matchers::WithinRel(2.748376143938713, 1e-15));  // numpy std(ddof=1)
  // numpy.percentile(x, levels); 90 % is 6.8999999999999995, numpy's rounding of 6 + 3 * 0.3
  const std::vector<double> numpy = {1.0, 1.0, 1.75, 3.5, 4.375, 5.25, 0x1.b999999999999p+2, 9.0};
  REQUIRE(s.percentiles.size() == numpy.size());
  for (std::size_t i = 0; i < numpy.size(); ++i)
    CHECK(s.percentiles[i] == numpy[i]);
}

TEST_CASE("summarise: non-finite values are skipped and counted out", "[study][statistics]") {
  const std::vector<double> levels = {50, -1, 101, not_a_number};
  const auto s = summarise(
      std::vector<double>{not_a_number, 3, 1, infinity, 4, -infinity, 1, 5, 9, not_a_number, 2, 6}, levels);
  CHECK(s.count == 8);
  CHECK(s.mean == 3.875);
  CHECK(s.percentiles[0] == 3.5);
  CHECK(std::isnan(s.percentiles[1]));  // levels outside [0, 100] give NaN, not an exception
  CHECK(std::isnan(s.percentiles[2]));
  CHECK(std::isnan(s.percentiles[3]));

  const auto empty = summarise(std::vector<double>{not_a_number, not_a_number}, levels);
  CHECK(empty.count == 0);
  CHECK((std::isnan(empty.mean) && std::isnan(empty.std) && std::isnan(empty.min) && std::isnan(empty.max)));
  REQUIRE(empty.percentiles.size() == levels.size());
  CHECK(std::all_of(empty.percentiles.begin(), empty.percentiles.end(),
                    [](double p) { return std::isnan(p); }));

  const auto one = summarise(std::vector<double>{7.5}, levels);
  CHECK(one.count == 1);
  CHECK((one.mean == 7.5 && one.min == 7.5 && one.max == 7.5 && one.percentiles[0] == 7.5));
  CHECK(std::isnan(one.std));  // n - 1 = 0: no spread estimate
}

TEST_CASE("summarise: the standard deviation is exact where one pass over the sums fails",
          "[study][statistics]") {
  // {1e9+1, 1e9+2, 1e9+3}: exact in doubles, mean 1e9+2, deviations -1, 0, 1, so the sample std is 1. The
  // one-pass form (sum x^2 - n mean^2) / (n - 1) subtracts two numbers near 3e18, where doubles are 512
  // apart: their difference is 0 or a multiple of 512, never the exact 2. Two passes sum the deviations'
  // squares, exactly 2.
  const auto s = summarise(std::vector<double>{1e9 + 1, 1e9 + 2, 1e9 + 3}, std::vector<double>{50});
  CHECK(s.mean == 1e9 + 2);
  CHECK_THAT(s.std, Catch::Matchers::WithinRel(1.0, 1e-12));
}

TEST_CASE("summarise: mean, std and median of a normal tension sample within their standard errors",
          "[study][statistics]") {
  constexpr double mean = 1.2e6, sigma = 3.0e4;  // N: a tension-like scale, where one-pass sums lose digits
  constexpr std::size_t n = 2000;
  Uniforms u(11);
  const auto s = summarise(normal_sample(u, mean, sigma, n), std::vector<double>{50});
  const double sn = std::sqrt(static_cast<double>(n));
  CHECK(std::abs(s.mean - mean) < n_standard_errors * sigma / sn);
  // SE of the sample std of a normal sample: sigma / sqrt(2 (n - 1)) (Kendall & Stuart, vol. 1, 10.8)
  CHECK(std::abs(s.std - sigma) < n_standard_errors * sigma / std::sqrt(2.0 * (n - 1)));
  // SE of the sample median of a normal sample: sqrt(pi / 2) sigma / sqrt(n) (asymptotic, same source)
  CHECK(std::abs(s.percentiles[0] - mean) < n_standard_errors * std::sqrt(std::numbers::pi / 2) * sigma / sn);
}

TEST_CASE("fit_gumbel: recovers location and scale within 4 asymptotic standard errors",
          "[study][statistics]") {
  const auto [mu, beta, seed] = GENERATE(table<double, double, std::uint64_t>({
      {0.0, 1.0, 21},        // standard
      {1.2e6, 4.0e4, 22},    // maxima of a tension, N
      {2.5e-3, 1.0e-4, 23},  // maxima of a small displacement, m
      {-40.0, 5.0, 24},      // negative location
  }));
  constexpr std::size_t n = 2000;
  Uniforms u(seed);
  const auto fit = fit_gumbel(gumbel_sample(u, mu, beta, n));
  REQUIRE(fit.converged);
  const double sn = std::sqrt(static_cast<double>(n));
  CHECK(std::abs(fit.location - mu) < n_standard_errors * std::sqrt(var_location) * beta / sn);
  CHECK(std::abs(fit.scale - beta) < n_standard_errors * std::sqrt(var_scale) * beta / sn);
  // The 90 % value mu + y beta (y = -ln(-ln 0.9)): Var = (V_mu + y^2 V_beta + 2 y C) beta^2 / n.
  const double y = -std::log(-std::log(0.9));
  const double var_p90 = var_location + y * y * var_scale + 2.0 * y * cov_location_scale;
  CHECK(std::abs(gumbel_quantile(fit, 0.9) - (mu + y * beta)) <
        n_standard_errors * std::sqrt(var_p90) * beta / sn);
}

TEST_CASE("fit_gumbel: the likelihood equations hold at the fit and agree with scipy",
          "[study][statistics]") {
  const std::vector<double> x = {412.3, 398.1, 455.0, 430.2, 401.7, 477.9, 419.4, 441.6, 395.2, 463.8};
  const auto fit = fit_gumbel(x);
  REQUIRE(fit.converged);
  // scipy 1.10 stats.gumbel_r.fit(x), which solves the same profile equation (Evans, Hastings & Peacock,
  // Statistical Distributions, 3rd ed., p. 101) with brentq to ~1e-12.
  CHECK_THAT(fit.location, Catch::Matchers::WithinRel(416.2693694544885, 1e-9));
  CHECK_THAT(fit.scale, Catch::Matchers::WithinRel(22.46825719917374, 1e-9));
  // d/dmu: mean(exp(-(x - mu) / beta)) = 1; d/dbeta: beta = mean(x) - mean((x - mu) exp(-(x - mu) / beta)).
  double e = 0.0, xe = 0.0, mean = 0.0;
  for (double xi : x) {
    const double w = std::exp(-(xi - fit.location) / fit.scale);
    e += w / x.size();
    xe += (xi - fit.location) * w / x.size();
    mean += xi / x.size();
  }
  CHECK_THAT(e, Catch::Matchers::WithinRel(1.0, 1e-12));
  CHECK_THAT(fit.scale, Catch::Matchers::WithinRel(mean - fit.location - xe, 1e-12));
}

TEST_CASE("fit_gumbel: equivariant under a change of unit and origin", "[study][statistics]") {
  Uniforms u(31);
  const auto x = gumbel_sample(u, 0.0, 1.0, 200);
  std::vector<double> y(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    y[i] = 9.81e5 + 2.0e4 * x[i];
  const auto fx = fit_gumbel(x), fy = fit_gumbel(y);
  REQUIRE((fx.converged && fy.converged));
  CHECK_THAT(fy.location, Catch::Matchers::WithinRel(9.81e5 + 2.0e4 * fx.location, 1e-12));
  CHECK_THAT(fy.scale, Catch::Matchers::WithinRel(2.0e4 * fx.scale, 1e-10));
}

TEST_CASE("fit_gumbel and gumbel_extremes: degenerate samples give NaN, never throw or loop",
          "[study][statistics]") {
  const std::vector<std::vector<double>> degenerate = {{},
                                                       {5.0},
                                                       {5.0, not_a_number},
                                                       {not_a_number, infinity, -infinity},
                                                       {3.0, 3.0, 3.0, 3.0},
                                                       {1e6, 1e6, not_a_number, 1e6}};
  for (const auto& x : degenerate) {
    const auto fit = fit_gumbel(x);
    CHECK_FALSE(fit.converged);
    CHECK((std::isnan(fit.location) && std::isnan(fit.scale)));
    CHECK(std::isnan(gumbel_quantile(fit, 0.9)));
    const auto e = gumbel_extremes(x, 1, 50);
    CHECK((std::isnan(e.mpm) && std::isnan(e.p90) && std::isnan(e.mpm_ci.low) && std::isnan(e.p90_ci.high)));
  }
  // Two distinct values are enough for a likelihood maximum.
  CHECK(fit_gumbel(std::vector<double>{1.0, 2.0}).converged);
  // The quantile is defined for p in (0, 1) only.
  const auto fit = fit_gumbel(std::vector<double>{1.0, 2.0, 4.0});
  CHECK(std::isnan(gumbel_quantile(fit, 0.0)));
  CHECK(std::isnan(gumbel_quantile(fit, 1.0)));
  CHECK(gumbel_quantile(fit, std::exp(-1.0)) == fit.location);  // -ln(-ln e^-1) = 0: the mode
}

TEST_CASE("gumbel_extremes: deterministic in the seed, intervals around the estimates",
          "[study][statistics]") {
  Uniforms u(41);
  const auto x = gumbel_sample(u, 1.0e6, 3.0e4, 60);
  const auto a = gumbel_extremes(x, 7, 300), b = gumbel_extremes(x, 7, 300), c = gumbel_extremes(x, 8, 300);
  REQUIRE(a.fit.converged);
  CHECK(a.resamples_used == 300);
  CHECK(a.mpm == a.fit.location);
  CHECK(a.p90 == gumbel_quantile(a.fit, 0.9));
  CHECK((a.mpm_ci.low == b.mpm_ci.low && a.mpm_ci.high == b.mpm_ci.high && a.p90_ci.low == b.p90_ci.low &&
         a.p90_ci.high == b.p90_ci.high));
  CHECK(a.mpm_ci.low != c.mpm_ci.low);
  CHECK((a.mpm_ci.low < a.mpm && a.mpm < a.mpm_ci.high));
  CHECK((a.p90_ci.low < a.p90 && a.p90 < a.p90_ci.high));
  // The bootstrap spread is an estimate of the sampling spread: the 90 % interval is about
  // 2 x 1.645 standard errors wide. Within a factor 1.5 at n = 60, 300 resamples.
  const double se_mpm = std::sqrt(var_location / 60.0) * a.fit.scale;
  CHECK(a.mpm_ci.high - a.mpm_ci.low > 2 * 1.645 * se_mpm / 1.5);
  CHECK(a.mpm_ci.high - a.mpm_ci.low < 2 * 1.645 * se_mpm * 1.5);
  // A wider confidence gives a wider interval from the same resamples.
  const auto w = gumbel_extremes(x, 7, 300, 0.99);
  CHECK((w.mpm_ci.low < a.mpm_ci.low && w.mpm_ci.high > a.mpm_ci.high));
}

TEST_CASE("gumbel_extremes: the 90 % intervals cover the true MPM and P90 in about 90 % of experiments",
          "[study][statistics]") {
  constexpr double mu = 5.0e5, beta = 2.0e4;
  constexpr int experiments = 200, resamples = 200;
  constexpr std::size_t n = 50;
  const double true_p90 = mu - beta * std::log(-std::log(0.9));
  int mpm_covered = 0, p90_covered = 0;
  for (int k = 0; k < experiments; ++k) {
    Uniforms u(51, static_cast<std::uint64_t>(k));
    const auto e =
        gumbel_extremes(gumbel_sample(u, mu, beta, n), 1000 + static_cast<std::uint64_t>(k), resamples);
    mpm_covered += e.mpm_ci.low <= mu && mu <= e.mpm_ci.high;
    p90_covered += e.p90_ci.low <= true_p90 && true_p90 <= e.p90_ci.high;
  }
  // The count of covering intervals is binomial(200, 0.9): 3 standard deviations are 0.064 in the rate.
  // (The percentile bootstrap under-covers by O(1/n); at n = 50 a Python prototype gave 0.90 and 0.87.)
  const double bound = 3.0 * std::sqrt(0.9 * 0.1 / experiments);
  CHECK(std::abs(mpm_covered / double(experiments) - 0.9) < bound);
  CHECK(std::abs(p90_covered / double(experiments) - 0.9) < bound);
}

TEST_CASE("rayleigh_mpm and zero_crossing_period: closed forms and edge cases", "[study][statistics]") {
  // n = 10800 s / 10.8 s = 1000 up-crossings: sqrt(2 ln 1000) = 3.7169221888498383
  CHECK_THAT(rayleigh_mpm(2.0e5, 1.0e4, 10800.0, 10.8),
             Catch::Matchers::WithinRel(2.0e5 + 1.0e4 * 3.7169221888498383, 1e-14));
  CHECK(rayleigh_mpm(2.0e5, 1.0e4, 5.0, 10.0) == 2.0e5);   // half a cycle: the mean
  CHECK(rayleigh_mpm(2.0e5, 1.0e4, 10.0, 10.0) == 2.0e5);  // n = 1: sqrt(2 ln 1) = 0
  CHECK(std::isnan(rayleigh_mpm(2.0e5, -1.0, 100.0, 10.0)));
  CHECK(std::isnan(rayleigh_mpm(2.0e5, 1.0, 100.0, 0.0)));
  CHECK(std::isnan(rayleigh_mpm(not_a_number, 1.0, 100.0, 10.0)));
  // A sinusoid A sin(w t): sigma = A / sqrt 2, sigma_xdot = A w / sqrt 2, so Tz is its period.
  const double w = 2.0 * std::numbers::pi / 8.0, a = 3.0;
  CHECK_THAT(zero_crossing_period(a / std::sqrt(2.0), a * w / std::sqrt(2.0)),
             Catch::Matchers::WithinRel(8.0, 1e-15));
  CHECK(std::isnan(zero_crossing_period(1.0, 0.0)));
  CHECK(std::isnan(zero_crossing_period(-1.0, 1.0)));
}

TEST_CASE("rayleigh_mpm: agrees with the maxima of a simulated Gaussian process", "[study][statistics]") {
  // A Gaussian process with a flat spectrum over w0 (1 +- 0.4), Tp = 10 s: K components with Rayleigh
  // amplitudes and uniform phases at jittered frequencies (no repetition within a record). Each record of
  // T = 1000 s (~100 up-crossings) is stepped by rotating phasors; its maximum is refined by a parabola
  // through the three samples around it (error O(dt^4), far below the tolerance).
  // The band is "narrow" in Ochi's sense (peaks ~ up-crossings) but not so narrow that successive peaks
  // cluster: at +-20 % the Python prototype found the fitted mode 5 % below Ochi (fewer independent peaks).
  constexpr int K = 96, records = 200;
  constexpr double w0 = 2.0 * std::numbers::pi / 10.0, half_band = 0.4, duration = 1000.0, dt = 0.5;
  const auto steps = static_cast<std::size_t>(duration / dt);
  const double dw = 2.0 * half_band * w0 / K;
  const double s_w = 1.0;  // spectral density, m^2 s
  Uniforms u(61);
  double var = 0.0, var_rate = 0.0;
  std::vector<double> maxima;
  long up_crossings = 0;
  std::vector<std::complex<double>> phasor(K), rotation(K);
  for (int r = 0; r < records; ++r) {
    for (int k = 0; k < K; ++k) {
      const double wk = w0 * (1.0 - half_band) + dw * (k + u.next());
      const double amp = std::sqrt(2.0 * s_w * dw) * std::sqrt(-std::log(u.next()));  // E amp^2 = 2 S dw
      phasor[k] = std::polar(amp, 2.0 * std::numbers::pi * u.next());
      rotation[k] = std::polar(1.0, wk * dt);
      if (r == 0) {  // the spectral moments, from the first record's frequencies (the band is the same)
        var += s_w * dw;
        var_rate += s_w * dw * wk * wk;
      }
    }
    std::vector<double> x(steps);
    for (std::size_t i = 0; i < steps; ++i) {
      double sum = 0.0;
      for (int k = 0; k < K; ++k) {
        sum += phasor[k].real();
        phasor[k] *= rotation[k];
      }
      x[i] = sum;
      if (i > 0 && x[i - 1] < 0.0 && x[i] >= 0.0) ++up_crossings;
    }
    const std::size_t m = static_cast<std::size_t>(std::max_element(x.begin(), x.end()) - x.begin());
    double peak = x[m];
    if (m > 0 && m + 1 < steps) {
      const double y0 = x[m - 1], y1 = x[m], y2 = x[m + 1];
      const double d = 0.5 * (y0 - y2) / (y0 - 2.0 * y1 + y2);
      peak = y1 - 0.25 * (y0 - y2) * d;
    }
    maxima.push_back(peak);
  }
  const double sigma = std::sqrt(var);
  const double tz = zero_crossing_period(sigma, std::sqrt(var_rate));

  // Rice's mean period against the counted up-crossings: a Poisson count would have relative SE
  // 1/sqrt(count); crossings are more regular than that, so this is conservative.
  const double counted_tz = records * duration / static_cast<double>(up_crossings);
  CHECK(std::abs(counted_tz / tz - 1.0) < n_standard_errors / std::sqrt(static_cast<double>(up_crossings)));

  // The maximum of a record has (Rice, Poisson up-crossings of high levels) P(M < a) = exp(-n e^{-u}),
  // u = a^2 / 2 sigma^2: to first order a Gumbel with location sigma sqrt(2 ln n), Ochi's MPM. Tolerance:
  // 4 SEs of the fitted location, plus the second-order gap to the exact mode, sqrt(2 ln n + 1 / ln n).
  const auto fit = fit_gumbel(maxima);
  REQUIRE(fit.converged);
  const double n = duration / tz, ln_n = std::log(n);
  const double ochi = rayleigh_mpm(0.0, sigma, duration, tz);
  const double model_gap = sigma * (std::sqrt(2.0 * ln_n + 1.0 / ln_n) - std::sqrt(2.0 * ln_n));
  const double se = std::sqrt(var_location / records) * fit.scale;
  INFO("fitted mode " << fit.location / sigma << " sigma, Ochi " << ochi / sigma << " sigma, n " << n);
  CHECK(std::abs(fit.location - ochi) < n_standard_errors * se + model_gap);
}
