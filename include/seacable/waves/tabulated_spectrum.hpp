// SPDX-License-Identifier: MIT
// A user's spectrum given as a table of S(omega): measured, hindcast, or from another tool.
#pragma once

#include <array>
#include <vector>

#include "seacable/waves/spectrum.hpp"

namespace seacable::waves {

/// S(omega) interpolated linearly between the table's points and zero outside them.
class TabulatedSpectrum final : public Spectrum {
 public:
  /// Points [omega (rad/s), S (m^2 s/rad)]: at least 2, omega > 0 strictly increasing, S >= 0.
  explicit TabulatedSpectrum(std::vector<std::array<double, 2>> points);
  [[nodiscard]] double density(double omega) const override;
  [[nodiscard]] std::vector<double> features() const override;

 private:
  std::vector<std::array<double, 2>> points_;
};

}  // namespace seacable::waves
