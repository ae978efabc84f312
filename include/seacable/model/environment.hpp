// SPDX-License-Identifier: MIT
// The water, seabed and current a cable system sits in.
#pragma once

#include <Eigen/Core>
#include <limits>
#include <string>
#include <vector>

namespace seacable::model {

/// Seabed contact: a penalty spring-damper per unit length with regularised Coulomb friction.
/// The seabed is the plane z = -water_depth, optionally tilted by `slope` towards `slope_heading`.
struct Seabed {
  double stiffness = 1.0e5;         ///< N/m/m: normal force per unit line length per metre of penetration
  double damping_ratio = 0.5;       ///< -: fraction of critical damping of a node on its seabed spring
  double slope = 0.0;               ///< rad: inclination of the seabed plane, [0, pi/4)
  double slope_heading = 0.0;       ///< rad: direction (from +x towards +y) in which the seabed deepens
  double friction_axial = 0.0;      ///< -: Coulomb coefficient along the line
  double friction_lateral = 0.0;    ///< -: Coulomb coefficient across the line
  double friction_velocity = 0.01;  ///< m/s: slip speed at which friction reaches its full value
};

enum class CurrentProfile { uniform, power_law, table };

/// Steady current: speed as a function of depth below the mean water level, one direction.
struct Current {
  CurrentProfile profile = CurrentProfile::uniform;
  double surface_speed = 0.0;    ///< m/s: speed at the mean water level (uniform and power law)
  double heading = 0.0;          ///< rad: direction the current flows towards, from +x towards +y
  double exponent = 1.0 / 7.0;   ///< -: power-law exponent, u(z) = u0 ((d + z)/d)^exponent
  std::vector<double> depths{};  ///< m: table depths below the mean level, strictly increasing, >= 0
  std::vector<double> speeds{};  ///< m/s: table speeds at `depths`
};

/// Coordinates: z up, origin at the mean free surface; the seabed is at z = -water_depth under the origin.
struct Environment {
  /// m: depth of the seabed under the origin; NaN until set, so that an unset depth fails every check.
  double water_depth = std::numeric_limits<double>::quiet_NaN();
  double water_density = 1025.0;  ///< kg/m^3
  double gravity = 9.80665;       ///< m/s^2
  Seabed seabed{};
  Current current{};

  /// Height z of the seabed under the horizontal position (x, y) [m].
  [[nodiscard]] double seabed_z(double x, double y) const;
};

}  // namespace seacable::model
