// SPDX-License-Identifier: MIT
// Whether one sea state meets one criterion: the statistic of its realisations, its confidence interval,
// and pass / fail / undecided from the side of the interval that faces the limit (docs/envelope.md).
#pragma once

#include <cstdint>
#include <span>

#include "seacable/envelope/envelope.hpp"
#include "seacable/study/statistics.hpp"

namespace seacable::envelope {

namespace statistics_detail = study::statistics_detail;

enum class Decision : std::int32_t { pass = 1, fail = 2, undecided = 3 };

struct CriterionOutcome {
  double estimate = statistics_detail::nan, low = statistics_detail::nan, high = statistics_detail::nan;
  double limit = statistics_detail::nan;  ///< absolute, in the metric's unit
  Decision decision = Decision::undecided;
};

/// The exact (Clopper-Pearson) two-sided interval at `confidence` of a binomial proportion, `events` of
/// `trials`: [B(a/2; k, n-k+1), B(1-a/2; k+1, n-k)] with B the beta quantile and a = 1 - confidence, the
/// low end 0 when k = 0 and the high end 1 when k = n. NaN for trials < 1.
[[nodiscard]] study::Interval clopper_pearson(std::int64_t events, std::int64_t trials, double confidence);

/// The criterion's statistic over `values` (one per successful run; 0/1 indicators for a probability)
/// with its interval at `confidence`, judged against `limit`. Gumbel figures take their bootstrap
/// stream from `seed`. A statistic that cannot be estimated (too few values, no spread) is undecided.
[[nodiscard]] CriterionOutcome judge(const Criterion& criterion, double limit, std::span<const double> values,
                                     double confidence, int resamples, std::uint64_t seed);

/// The criterion judged on one exact figure, as the frequency domain gives (every realisation of a sea
/// state the same expectation, nothing to fit or bootstrap): estimate = low = high = `value`, decided on
/// it. A probability's figure is the 0/1 indicator itself.
[[nodiscard]] CriterionOutcome judge_value(const Criterion& criterion, double limit, double value);

}  // namespace seacable::envelope
