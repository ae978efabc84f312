// SPDX-License-Identifier: MIT
// Directional spreading of wave energy about a mean heading: long-crested, cos-2s or cos^n.
#pragma once

#include <vector>

namespace seacable::waves {

enum class SpreadingKind {
  none,    ///< long-crested: every component travels towards the mean heading
  cos_2s,  ///< D(a) = Gamma(s+1) / (2 sqrt(pi) Gamma(s+1/2)) cos^(2s)(a/2), |a| <= pi
  cos_n,   ///< D(a) = Gamma(1+n/2) / (sqrt(pi) Gamma(1/2+n/2)) cos^n(a), |a| <= pi/2
};

/// A frequency-independent spreading function D of the angle a from the mean heading [rad], normalised so
/// that its integral over its range is 1. The normalisations are the closed forms of the integrals of
/// cos^(2s)(a/2) and cos^n(a) (Wallis); tests/waves checks them by quadrature.
class Spreading {
 public:
  /// `exponent` is s for cos_2s, n for cos_n, > 0; ignored for none.
  explicit Spreading(SpreadingKind kind = SpreadingKind::none, double exponent = 2.0);
  [[nodiscard]] SpreadingKind kind() const { return kind_; }
  /// D(a) [1/rad].
  [[nodiscard]] double density(double angle) const;
  /// The angle from the mean heading whose cumulative probability is u in [0, 1): inverse of the CDF,
  /// interpolated in a table of 2049 points; 0 for long-crested seas.
  [[nodiscard]] double sample(double u) const;

 private:
  SpreadingKind kind_;
  double exponent_;
  double normalisation_ = 1.0;
  double half_range_ = 0.0;
  std::vector<double> cdf_;  // at angles -half_range + i * 2 half_range / (n - 1)
};

}  // namespace seacable::waves
