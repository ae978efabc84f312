// SPDX-License-Identifier: MIT
// The share of time an operation is workable at a site: the probability mass of the site's scatter
// diagram inside a design variant's envelope (docs/envelope.md, Workability).
#pragma once

#include <span>

#include "seacable/envelope/envelope.hpp"
#include "seacable/envelope/search.hpp"

namespace seacable::envelope {

/// The limiting Hs of a design variant at the scatter's heading and peak period `tp`: a cell's last
/// passing level where `tp` is one of the envelope's; between two of them the smaller of their limits (no
/// interpolation: the limit need not be monotone in Tp, and a limit is only claimed where shown); 0 outside
/// the envelope's Tp range and where even hs_min does not pass.
[[nodiscard]] double limit_at(const Envelope& envelope, std::span<const CellLimit> cells, std::int64_t design,
                              std::size_t heading_index, double tp);

/// The limit for a sea coming from any heading (rad): at one of the envelope's headings its limit, between
/// two neighbouring ones (around the circle) the smaller of their limits at `tp`.
[[nodiscard]] double limit_for_heading(const Envelope& envelope, std::span<const CellLimit> cells,
                                       std::int64_t design, double heading, double tp);

/// Sum of the probabilities of the scatter rows with Hs at most the limit at their Tp, over the sum of all
/// of them: a share in [0, 1]; NaN when the probabilities sum to 0. With a heading distribution, the sum
/// runs over (row, heading) pairs with probability P(row) x P(heading) and the limit for that heading
/// (limit_for_heading); else every row is at the scatter's heading_index.
[[nodiscard]] double workability(const Envelope& envelope, std::span<const CellLimit> cells,
                                 std::int64_t design, const ScatterDiagram& scatter);

}  // namespace seacable::envelope
