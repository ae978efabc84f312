// SPDX-License-Identifier: MIT
// The alpha factor looked up in a user table.
#include "seacable/envelope/alpha_factor.hpp"

#include <cmath>

#include "seacable/study/statistics.hpp"

namespace seacable::envelope {

double reference_period(const AlphaTable& t) noexcept {
  return t.operation + t.contingency;
}

double alpha_factor(const AlphaTable& t, double t_r, double hs) noexcept {
  constexpr double none = study::statistics_detail::nan;
  if (!std::isfinite(hs) || !std::isfinite(t_r) || t.hs_bands.empty()) return none;
  std::size_t row = 0;
  while (row < t.reference_periods.size() && !(t_r < t.reference_periods[row]))
    ++row;
  if (row == t.reference_periods.size() || row >= t.alpha.size()) return none;
  std::size_t column = 0;
  while (column + 1 < t.hs_bands.size() && t.hs_bands[column + 1] <= hs)
    ++column;
  return column < t.alpha[row].size() ? t.alpha[row][column] : none;
}

double forecast_limit(const AlphaTable& t, double design_limit) noexcept {
  return alpha_factor(t, reference_period(t), design_limit) * design_limit;
}

}  // namespace seacable::envelope
