// SPDX-License-Identifier: MIT
// Per-case statistics across realisations: sample summary, Gumbel extremes with bootstrap intervals, and
// the Rayleigh (Ochi) most probable maximum of one record (docs/statistics.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

namespace seacable::study {

namespace statistics_detail {
inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();
}  // namespace statistics_detail

struct SampleSummary {
  double mean = statistics_detail::nan, std = statistics_detail::nan, min = statistics_detail::nan,
         max = statistics_detail::nan;
  std::vector<double> percentiles;  ///< one per requested level, in the order asked
  std::size_t count = 0;            ///< number of finite values used
};

/// Sample statistics of the finite values of x (NaN and +-inf are skipped; `count` says how many were
/// used). `std` is the sample standard deviation (n - 1), NaN for a single value. Percentiles at `levels`
/// in [0, 100] by linear interpolation between order statistics (Hyndman-Fan type 7, numpy's default);
/// a level outside [0, 100] or NaN gives NaN. Empty input: NaNs (one per level), count 0.
[[nodiscard]] SampleSummary summarise(std::span<const double> x, std::span<const double> levels);

/// Type-7 quantile of values already sorted ascending, p in [0, 1] (NaN outside or when empty).
[[nodiscard]] double sorted_quantile(std::span<const double> sorted, double p);

/// mu and beta of F(x) = exp(-exp(-(x - mu) / beta)), in the unit of the maxima.
struct GumbelFit {
  double location = statistics_detail::nan, scale = statistics_detail::nan;
  bool converged = false;
};

/// Maximum-likelihood Gumbel (EV type I, maxima) fit of the finite values of `maxima`. Needs >= 2 finite
/// values with nonzero spread; otherwise (or if the root finder fails) not converged and NaN. Never throws.
[[nodiscard]] GumbelFit fit_gumbel(std::span<const double> maxima);

/// mu - beta ln(-ln p): the value not exceeded with probability p in (0, 1); NaN outside or if not converged.
[[nodiscard]] double gumbel_quantile(const GumbelFit& fit, double non_exceedance);

struct Interval {
  double low = statistics_detail::nan, high = statistics_detail::nan;
};

struct GumbelExtremes {
  GumbelFit fit;
  double mpm = statistics_detail::nan;  ///< most probable maximum = the mode = location
  double p90 = statistics_detail::nan;  ///< 90 % non-exceedance value
  Interval mpm_ci, p90_ci;              ///< percentile bootstrap confidence intervals
  int resamples_used = 0;  ///< bootstrap resamples whose fit converged (the intervals use only these)
};

/// Fit plus percentile-bootstrap intervals. Resampling is deterministic: a counter-based Random123 Philox
/// stream keyed by `seed` (identical results on any machine, rank or thread, in any order). `confidence`
/// in (0, 1), e.g. 0.9 gives the 5 %..95 % interval. The intervals are NaN when the fit does not converge,
/// `resamples` < 2 or fewer than 2 resamples converge. Never throws.
[[nodiscard]] GumbelExtremes gumbel_extremes(std::span<const double> maxima, std::uint64_t seed,
                                             int resamples = 1000, double confidence = 0.9);

/// Rayleigh (Ochi) most probable maximum of a narrow-banded Gaussian process from one record:
/// mean + std sqrt(2 ln n), n = duration / tz (the number of zero up-crossings). For n <= 1 (a record
/// shorter than one mean period) the logarithm is taken as 0 and the mean is returned. NaN when std < 0,
/// duration < 0, tz <= 0 or any argument is not finite.
[[nodiscard]] double rayleigh_mpm(double mean, double std, double duration, double tz);

/// The mean zero-up-crossing period from the spectral estimate Tz = 2 pi sigma_x / sigma_xdot (Rice):
/// `std` of the process and `rate_std` of its time derivative. NaN when either is negative or not finite,
/// or rate_std is 0.
[[nodiscard]] double zero_crossing_period(double std, double rate_std);

}  // namespace seacable::study
