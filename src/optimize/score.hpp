// SPDX-License-Identifier: MIT
// An evaluation's figures from its runs: each measure's statistic per sea state (the envelope's
// criteria code), aggregated over the sea states, and whether the constraints hold (private to optimize).
#pragma once

#include "seacable/optimize/optimizer.hpp"

namespace seacable::optimize::detail {

/// Fills objective, constraints, violation, feasible, failed and runs_failed of `e` from `e.runs` (sea
/// state slowest, settings.realisations or the validation count per sea state).
void score(const Settings& settings, Evaluation& e);

/// The largest violation relative to each constraint's limit (0 when all hold; +inf when failed).
[[nodiscard]] double relative_violation(const Settings& settings, const Evaluation& e);

/// Whether `a` is better than `b`: feasible before infeasible, then the lower objective (higher when
/// maximised), infeasible ones by their relative violation; ties keep the earlier.
[[nodiscard]] bool better(const Settings& settings, const Evaluation& a, const Evaluation& b);

}  // namespace seacable::optimize::detail
