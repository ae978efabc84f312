// SPDX-License-Identifier: MIT
// RAO interpolation in frequency and (periodic) heading.
#include "seacable/vessel/rao_table.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seacable::vessel {
namespace {

/// Lower index and weight of x in an ascending grid, clamped to the ends.
std::pair<std::size_t, double> bracket(const std::vector<double>& grid, double x) {
  if (grid.size() == 1 || x <= grid.front()) return {0, 0.0};
  if (x >= grid.back()) return {grid.size() - 2, 1.0};
  const auto hi = static_cast<std::size_t>(std::upper_bound(grid.begin(), grid.end(), x) - grid.begin());
  return {hi - 1, (x - grid[hi - 1]) / (grid[hi] - grid[hi - 1])};
}

Rao6 mix(const Rao6& a, const Rao6& b, double w) {
  Rao6 out;
  for (std::size_t k = 0; k < 6; ++k)
    out[k] = a[k] + w * (b[k] - a[k]);
  return out;
}

}  // namespace

RaoTable::RaoTable(std::vector<double> omega, std::vector<double> heading, std::vector<Rao6> values)
    : omega_(std::move(omega)), heading_(std::move(heading)), values_(std::move(values)) {
  if (omega_.empty() || heading_.empty() || values_.size() != omega_.size() * heading_.size())
    throw std::invalid_argument("RAO table: one value per (heading, frequency) pair is needed");
  if (!std::is_sorted(omega_.begin(), omega_.end()) ||
      std::adjacent_find(omega_.begin(), omega_.end()) != omega_.end())
    throw std::invalid_argument("RAO table: frequencies must increase strictly");
  if (!std::is_sorted(heading_.begin(), heading_.end()) ||
      std::adjacent_find(heading_.begin(), heading_.end()) != heading_.end() || heading_.front() < 0.0 ||
      heading_.back() >= 2.0 * std::numbers::pi)
    throw std::invalid_argument("RAO table: headings must increase strictly within [0, 360) deg");
}

Rao6 RaoTable::at_heading_index(std::size_t h, double omega) const {
  const auto [i, w] = bracket(omega_, omega);
  const std::size_t row = h * omega_.size();
  if (omega_.size() == 1) return values_[row];
  return mix(values_[row + i], values_[row + i + 1], w);
}

Rao6 RaoTable::at(double omega, double relative_heading) const {
  if (heading_.size() == 1) return at_heading_index(0, omega);
  const double two_pi = 2.0 * std::numbers::pi;
  double b = std::fmod(relative_heading, two_pi);
  if (b < 0.0) b += two_pi;
  // Between the last heading and the first + 2 pi the interval wraps.
  std::size_t lo, hi;
  double w;
  if (b < heading_.front() || b >= heading_.back()) {
    lo = heading_.size() - 1;
    hi = 0;
    const double start = heading_.back();
    const double span = heading_.front() + two_pi - start;
    w = (b >= start ? b - start : b + two_pi - start) / span;
  } else {
    const auto [i, wi] = bracket(heading_, b);
    lo = i;
    hi = i + 1;
    w = wi;
  }
  return mix(at_heading_index(lo, omega), at_heading_index(hi, omega), w);
}

RaoTable uniform_rao(const Rao6& rao) {
  return RaoTable({1.0}, {0.0}, {rao});
}

}  // namespace seacable::vessel
