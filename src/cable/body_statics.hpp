// SPDX-License-Identifier: MIT
// The static equilibrium of free rigid bodies on their lines: the outer iterations of solve_statics.
#pragma once

#include <functional>

#include "seacable/cable/statics.hpp"

namespace seacable::cable {

/// Newton iterations on the poses of the free bodies; `first_lines` solves the lines from their straight
/// guess with the bodies at their initial poses, and later inner solves start from the last one.
[[nodiscard]] StaticsResult solve_body_statics(CableSystem& system, const StaticsOptions& options,
                                               const std::function<StaticsResult()>& first_lines);

}  // namespace seacable::cable
