// SPDX-License-Identifier: MIT
// One start's NLopt object: the algorithm by name (with its local algorithm for AUGLAG and MLSL), bounds in
// scaled variables, stopping rules, and the objective and constraints answered through `ask` (private).
#pragma once

#include <string>
#include <vector>

#include "seacable/optimize/problem.hpp"
#include "stepped_starts.hpp"

namespace seacable::optimize::detail {

/// Runs NLopt from `x0` (variables' units) to its end, asking for every point (in the variables' units).
/// `seed` keys NLopt's random numbers (CRS2, ISRES, MLSL). Returns NLopt's outcome, e.g. "XTOL_REACHED".
[[nodiscard]] std::string optimise_from(const Problem& problem, const std::vector<double>& x0,
                                        unsigned long seed, const Ask& ask);

}  // namespace seacable::optimize::detail
