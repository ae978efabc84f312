// SPDX-License-Identifier: MIT
// Statistics per sea state through envelope::judge, aggregated over the sea states.
#include "score.hpp"

#include <algorithm>
#include <cmath>

#include "seacable/envelope/decision.hpp"

namespace seacable::optimize::detail {
namespace {

/// SplitMix64's finaliser: a bootstrap stream per (seed, sea state, measure), the same at every
/// evaluation, so that the bootstrap's resampling is a common random number too.
std::uint64_t mix(std::uint64_t h, std::uint64_t x) {
  h ^= x + 0x9e3779b97f4a7c15ULL + (h << 6) + (h >> 2);
  h ^= h >> 30, h *= 0xbf58476d1ce4e5b9ULL;
  h ^= h >> 27, h *= 0x94d049bb133111ebULL;
  return h ^ (h >> 31);
}

constexpr auto ok = static_cast<std::int32_t>(study::RunState::ok);

/// One measure's aggregated figure. `high_is_worse` picks the worst sea state's side; `side` is the
/// interval end used (0 estimate, +1 high, -1 low).
double measure(const Settings& s, const Evaluation& e, const envelope::Criterion& c, const RowValue& value,
               Aggregate over, bool high_is_worse, int side, std::uint64_t k) {
  const std::size_t states = s.sea_state_weights.size();
  double sum = 0, weights = 0, worst = NAN;
  std::vector<double> values;
  for (std::size_t st = 0; st < states; ++st) {
    values.clear();
    bool exact = true;  // frequency-domain rows: every realisation the same expectation
    for (const auto& r : e.runs)
      if (r.sea_state == static_cast<std::int64_t>(st) && r.status == ok) {
        values.push_back(value(r));
        exact = exact && r.analysis == static_cast<std::int32_t>(study::RunAnalysis::frequency);
      }
    const std::uint64_t seed = mix(mix(static_cast<std::uint64_t>(s.seed), st), k);
    // The bootstrap only where an interval is used: an estimate needs none.
    const auto o = exact && !values.empty() ? envelope::judge_value(c, NAN, values.front())
                                            : envelope::judge(c, NAN, values, s.confidence,
                                                              side == 0 ? 0 : s.bootstrap_resamples, seed);
    const double x = side > 0 ? o.high : side < 0 ? o.low : o.estimate;
    if (!std::isfinite(x)) return NAN;
    sum += s.sea_state_weights[st] * x, weights += s.sea_state_weights[st];
    if (std::isnan(worst) || (high_is_worse ? x > worst : x < worst)) worst = x;
  }
  if (over == Aggregate::worst) return worst;
  return weights > 0 ? sum / weights : NAN;
}

}  // namespace

void score(const Settings& s, Evaluation& e) {
  const auto& p = s.problem;
  e.runs_failed = static_cast<std::int64_t>(
      std::count_if(e.runs.begin(), e.runs.end(), [](const study::RunRow& r) { return r.status != ok; }));
  e.failed = e.runs_failed > 0;
  const bool maximise = p.objective.goal == Goal::maximise;
  e.objective = measure(s, e, p.objective.criterion, s.objective_value, p.objective.over, !maximise, 0, 0);
  e.failed = e.failed || !std::isfinite(e.objective);
  e.constraints.assign(p.constraints.size(), NAN);
  e.violation.assign(p.constraints.size(), NAN);
  e.feasible = !e.failed;
  for (std::size_t k = 0; k < p.constraints.size(); ++k) {
    const auto& c = p.constraints[k];
    const bool at_most = c.criterion.requirement == envelope::Requirement::at_most;
    const double limit = s.constraint_limits[k].at(static_cast<std::size_t>(e.design));
    double x = NAN;
    if (!c.sum.empty()) {
      x = s.design_sum(k, e.design, e.x);
    } else {
      const int side = c.bound == Bound::confident ? (at_most ? 1 : -1) : 0;
      x = measure(s, e, c.criterion, s.constraint_values[k], c.over, at_most, side, k + 1);
    }
    e.constraints[k] = x;
    e.violation[k] = at_most ? x - limit : limit - x;
    if (!std::isfinite(x)) e.failed = true;
    e.feasible = e.feasible && e.violation[k] <= 0;
  }
  if (e.failed) e.feasible = false;
}

double relative_violation(const Settings& s, const Evaluation& e) {
  if (e.failed) return HUGE_VAL;
  double worst = 0;
  for (std::size_t k = 0; k < e.violation.size(); ++k) {
    const double limit = s.constraint_limits[k].at(static_cast<std::size_t>(e.design));
    worst = std::max(worst, e.violation[k] / (limit != 0 ? std::abs(limit) : 1.0));
  }
  return worst;
}

bool better(const Settings& s, const Evaluation& a, const Evaluation& b) {
  if (a.feasible != b.feasible) return a.feasible;
  if (!a.feasible) return relative_violation(s, a) < relative_violation(s, b);
  return s.problem.objective.goal == Goal::minimise ? a.objective < b.objective : a.objective > b.objective;
}

}  // namespace seacable::optimize::detail
