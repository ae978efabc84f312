// SPDX-License-Identifier: MIT
// One criterion at one sea state: statistic, interval, decision.
#include "seacable/envelope/decision.hpp"

#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <vector>

namespace seacable::envelope {

study::Interval clopper_pearson(std::int64_t k, std::int64_t n, double confidence) {
  study::Interval out;
  if (n < 1 || k < 0 || k > n || !(confidence > 0 && confidence < 1)) return out;
  const double alpha = 1.0 - confidence;
  const auto kd = static_cast<double>(k), nd = static_cast<double>(n);
  out.low =
      k == 0 ? 0.0 : boost::math::quantile(boost::math::beta_distribution<>(kd, nd - kd + 1), alpha / 2);
  out.high =
      k == n ? 1.0 : boost::math::quantile(boost::math::beta_distribution<>(kd + 1, nd - kd), 1 - alpha / 2);
  return out;
}

namespace {

/// Estimate and interval of the statistic; NaN interval when it cannot be estimated.
CriterionOutcome estimate(const Criterion& c, std::span<const double> values, double confidence,
                          int resamples, std::uint64_t seed) {
  CriterionOutcome o;
  const auto n = static_cast<std::int64_t>(values.size());
  if (n == 0) return o;
  switch (c.statistic) {
    case Statistic::mpm:
    case Statistic::p90: {
      const auto g = study::gumbel_extremes(values, seed, resamples, confidence);
      const bool mpm = c.statistic == Statistic::mpm;
      o.estimate = mpm ? g.mpm : g.p90;
      o.low = mpm ? g.mpm_ci.low : g.p90_ci.low;
      o.high = mpm ? g.mpm_ci.high : g.p90_ci.high;
      return o;
    }
    case Statistic::mean: {
      const auto s = study::summarise(values, {});
      o.estimate = s.mean;
      if (n < 2 || !std::isfinite(s.std)) return o;
      const double t =
          boost::math::quantile(boost::math::students_t(static_cast<double>(n - 1)), 0.5 + confidence / 2);
      const double half = t * s.std / std::sqrt(static_cast<double>(n));
      o.low = s.mean - half, o.high = s.mean + half;
      return o;
    }
    case Statistic::max:
      // The sample maximum has no distribution-free upper bound: decided on its value.
      o.estimate = o.low = o.high = *std::max_element(values.begin(), values.end());
      return o;
    case Statistic::percentile: {
      const double level[] = {c.level};
      o.estimate = o.low = o.high = study::summarise(values, level).percentiles.front();
      return o;
    }
    case Statistic::probability: {
      const auto k = static_cast<std::int64_t>(
          std::count_if(values.begin(), values.end(), [](double x) { return x > 0.5; }));
      o.estimate = static_cast<double>(k) / static_cast<double>(n);
      const auto ci = clopper_pearson(k, n, confidence);
      o.low = ci.low, o.high = ci.high;
      return o;
    }
  }
  return o;
}

}  // namespace

namespace {

CriterionOutcome decide(const Criterion& c, double limit, CriterionOutcome o) {
  o.limit = limit;
  if (!std::isfinite(o.low) || !std::isfinite(o.high) || !std::isfinite(limit)) {
    o.decision = Decision::undecided;
  } else if (c.requirement == Requirement::at_most) {
    o.decision = o.high <= limit ? Decision::pass : o.low > limit ? Decision::fail : Decision::undecided;
  } else {
    o.decision = o.low >= limit ? Decision::pass : o.high < limit ? Decision::fail : Decision::undecided;
  }
  return o;
}

}  // namespace

CriterionOutcome judge(const Criterion& c, double limit, std::span<const double> values, double confidence,
                       int resamples, std::uint64_t seed) {
  return decide(c, limit, estimate(c, values, confidence, resamples, seed));
}

CriterionOutcome judge_value(const Criterion& c, double limit, double value) {
  CriterionOutcome o;
  o.estimate = o.low = o.high = value;
  return decide(c, limit, o);
}

}  // namespace seacable::envelope
