// SPDX-License-Identifier: MIT
// Sample summary of a case's realisations, and the one-record Rayleigh (Ochi) most probable maximum.
#include "seacable/study/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seacable::study {

namespace {

constexpr double missing = std::numeric_limits<double>::quiet_NaN();

// numpy's _lerp (numpy/lib/function_base.py): from the upper point when t >= 0.5, so that the result is
// exact at t = 1 and bit-identical to numpy.percentile.
double lerp_like_numpy(double a, double b, double t) {
  const double d = b - a;
  return t >= 0.5 ? b - d * (1.0 - t) : a + d * t;
}

}  // namespace

double sorted_quantile(std::span<const double> sorted, double p) {
  if (sorted.empty() || !(p >= 0.0 && p <= 1.0)) return missing;
  const double h = p * static_cast<double>(sorted.size() - 1);  // Hyndman-Fan type 7 virtual index
  const auto below = static_cast<std::size_t>(std::floor(h));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  return lerp_like_numpy(sorted[below], sorted[above], h - static_cast<double>(below));
}

SampleSummary summarise(std::span<const double> x, std::span<const double> levels) {
  SampleSummary s;
  std::vector<double> v;
  v.reserve(x.size());
  for (double xi : x)
    if (std::isfinite(xi)) v.push_back(xi);
  s.count = v.size();
  s.percentiles.assign(levels.size(), missing);
  if (v.empty()) return s;

  std::sort(v.begin(), v.end());
  // Two passes: tensions are ~1e6 N with spreads of ~1e3 N, where the one-pass sum of squares loses digits.
  double sum = 0.0;
  for (double xi : v)
    sum += xi;
  s.mean = sum / static_cast<double>(v.size());
  if (v.size() > 1) {
    double ss = 0.0;
    for (double xi : v)
      ss += (xi - s.mean) * (xi - s.mean);
    s.std = std::sqrt(ss / static_cast<double>(v.size() - 1));
  }
  s.min = v.front();
  s.max = v.back();
  for (std::size_t i = 0; i < levels.size(); ++i)
    s.percentiles[i] = sorted_quantile(v, levels[i] / 100.0);
  return s;
}

double rayleigh_mpm(double mean, double std, double duration, double tz) {
  if (!std::isfinite(mean) || !std::isfinite(std) || !std::isfinite(duration) || !std::isfinite(tz) ||
      std < 0.0 || duration < 0.0 || tz <= 0.0)
    return missing;
  // Fewer than one up-crossing: the asymptotic formula has no meaning; the mean is the honest central value
  // (and the formula's limit at n = 1).
  const double n = duration / tz;
  return n <= 1.0 ? mean : mean + std * std::sqrt(2.0 * std::log(n));
}

double zero_crossing_period(double std, double rate_std) {
  if (!std::isfinite(std) || !std::isfinite(rate_std) || std < 0.0 || !(rate_std > 0.0)) return missing;
  return 2.0 * std::numbers::pi * std / rate_std;
}

}  // namespace seacable::study
