// SPDX-License-Identifier: MIT
// A segment's hydrostatic and drag terms that the frequency domain's linearisation shares with the
// cable system's force evaluation: one definition, so that both lump the line the same way.
#pragma once

#include <Eigen/Core>
#include <cmath>
#include <numbers>

#include "seacable/cable/discretisation.hpp"

namespace seacable::cable {

/// Fraction of a segment below the mean water level, by linear interpolation of its end heights.
[[nodiscard]] inline double wetted_fraction(double za, double zb) {
  if (za <= 0.0 && zb <= 0.0) return 1.0;
  if (za >= 0.0 && zb >= 0.0) return 0.0;
  return (za < 0.0 ? -za : -zb) / std::abs(zb - za);
}

/// The wet weight the lumping hangs on each end of a segment whose ends are at heights za and zb [N]:
/// half its weight less the buoyancy of its wetted fraction.
[[nodiscard]] inline double half_wet_weight(const Segment& s, double za, double zb, double water_density,
                                            double gravity) {
  const double area = 0.25 * std::numbers::pi * s.diameter * s.diameter;
  return 0.5 * (s.mass_per_length - water_density * area * wetted_fraction(za, zb)) * s.unstretched_length *
         gravity;
}

/// d(|w| w)/dw = |w| I + w w^T / |w|, restricted to the subspace projected by P (w lies in it); 0 at rest.
[[nodiscard]] inline Eigen::Matrix3d quadratic_drag_tangent(const Eigen::Vector3d& w,
                                                            const Eigen::Matrix3d& projector) {
  const double speed = w.norm();
  if (speed < 1e-12) return Eigen::Matrix3d::Zero();
  return speed * projector + (w * w.transpose()) / speed;
}

}  // namespace seacable::cable
