// SPDX-License-Identifier: MIT
// Tabulated spectrum: linear interpolation, zero outside the table.
#include "seacable/waves/tabulated_spectrum.hpp"

#include <algorithm>
#include <stdexcept>

namespace seacable::waves {

TabulatedSpectrum::TabulatedSpectrum(std::vector<std::array<double, 2>> points) : points_(std::move(points)) {
  if (points_.size() < 2) throw std::invalid_argument("tabulated spectrum: at least 2 points are needed");
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!(points_[i][0] > 0.0) || !(points_[i][1] >= 0.0))
      throw std::invalid_argument("tabulated spectrum: omega must be > 0 and S >= 0");
    if (i > 0 && !(points_[i][0] > points_[i - 1][0]))
      throw std::invalid_argument("tabulated spectrum: omega must increase strictly");
  }
}

double TabulatedSpectrum::density(double omega) const {
  if (omega < points_.front()[0] || omega > points_.back()[0]) return 0.0;
  const auto hi = std::upper_bound(points_.begin(), points_.end(), omega,
                                   [](double w, const std::array<double, 2>& p) { return w < p[0]; });
  if (hi == points_.end()) return points_.back()[1];
  const auto& b = *hi;
  const auto& a = *(hi - 1);
  return a[1] + (omega - a[0]) / (b[0] - a[0]) * (b[1] - a[1]);
}

std::vector<double> TabulatedSpectrum::features() const {
  std::vector<double> f;
  f.reserve(points_.size());
  for (const auto& p : points_)
    f.push_back(p[0]);
  return f;
}

}  // namespace seacable::waves
