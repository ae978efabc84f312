// SPDX-License-Identifier: MIT
// DNV-ST-N001's alpha factor: the forecast limit OP_WF = alpha x OP_LIM of a weather-restricted operation,
// alpha from a user table by reference period and Hs (docs/envelope.md, Alpha factor).
#pragma once

#include "seacable/envelope/envelope.hpp"

namespace seacable::envelope {

/// The operation's reference period T_R = T_POP + T_C, s.
[[nodiscard]] double reference_period(const AlphaTable& table) noexcept;

/// alpha at reference period `t_r` (s) and design limit `hs` (m): the row of the first period above
/// t_r (a row holds for T_R below its period, as the standard's "T_R < 12 h"), the column of the last
/// band at or below hs (an Hs below the first band takes the first: alpha grows with Hs in the
/// standard's rows, so that is the safe side). NaN when t_r is not below the last period (the operation
/// is then not weather-restricted and the table does not apply) or hs is not finite.
[[nodiscard]] double alpha_factor(const AlphaTable& table, double t_r, double hs) noexcept;

/// OP_WF = alpha x OP_LIM at the table's own reference period; NaN where alpha or the limit is.
[[nodiscard]] double forecast_limit(const AlphaTable& table, double design_limit) noexcept;

}  // namespace seacable::envelope
