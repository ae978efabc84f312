// SPDX-License-Identifier: MIT
// Spreading functions, and their inverse cumulative distribution for drawing component directions.
#include "seacable/waves/spreading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace seacable::waves {
namespace {
constexpr std::size_t cdf_points = 2049;
}

Spreading::Spreading(SpreadingKind kind, double exponent) : kind_(kind), exponent_(exponent) {
  if (kind_ == SpreadingKind::none) return;
  if (!(exponent > 0.0)) throw std::invalid_argument("spreading exponent must be > 0");
  const double sqrt_pi = std::sqrt(std::numbers::pi);
  if (kind_ == SpreadingKind::cos_2s) {
    normalisation_ = std::exp(std::lgamma(exponent + 1.0) - std::lgamma(exponent + 0.5)) / (2.0 * sqrt_pi);
    half_range_ = std::numbers::pi;
  } else {
    normalisation_ =
        std::exp(std::lgamma(1.0 + exponent / 2.0) - std::lgamma(0.5 + exponent / 2.0)) / sqrt_pi;
    half_range_ = std::numbers::pi / 2.0;
  }
  // Cumulative distribution by the trapezoidal rule on a fine grid, rescaled to end exactly at 1.
  cdf_.assign(cdf_points, 0.0);
  const double h = 2.0 * half_range_ / static_cast<double>(cdf_points - 1);
  for (std::size_t i = 1; i < cdf_points; ++i) {
    const double a = -half_range_ + h * static_cast<double>(i);
    cdf_[i] = cdf_[i - 1] + 0.5 * h * (density(a - h) + density(a));
  }
  for (double& c : cdf_)
    c /= cdf_.back();
}

double Spreading::density(double angle) const {
  if (kind_ == SpreadingKind::none) return 0.0;
  if (std::abs(angle) > half_range_) return 0.0;
  if (kind_ == SpreadingKind::cos_2s)
    return normalisation_ * std::pow(std::cos(angle / 2.0), 2.0 * exponent_);
  return normalisation_ * std::pow(std::max(0.0, std::cos(angle)), exponent_);
}

double Spreading::sample(double u) const {
  if (kind_ == SpreadingKind::none) return 0.0;
  const auto it = std::upper_bound(cdf_.begin(), cdf_.end(), u);
  const std::size_t hi =
      std::clamp<std::size_t>(static_cast<std::size_t>(it - cdf_.begin()), 1, cdf_points - 1);
  const double c0 = cdf_[hi - 1], c1 = cdf_[hi];
  const double w = c1 > c0 ? (u - c0) / (c1 - c0) : 0.0;
  const double h = 2.0 * half_range_ / static_cast<double>(cdf_points - 1);
  return -half_range_ + h * (static_cast<double>(hi - 1) + std::clamp(w, 0.0, 1.0));
}

}  // namespace seacable::waves
