// SPDX-License-Identifier: MIT
// The properties of a cable, wire rope, chain or umbilical per unit length.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace seacable::model {

/// A point (strain, effective tension) of a tabulated axial stiffness curve.
using StrainTension = std::array<double, 2>;

struct LineType {
  std::string name{};
  double diameter = 0.0;         ///< m: hydrodynamic and volumetric diameter
  double mass_per_length = 0.0;  ///< kg/m: mass in air per unstretched metre
  double ea = 0.0;               ///< N: axial stiffness; 0 when `tension_strain` is given instead
  std::vector<StrainTension> tension_strain{};  ///< tabulated (strain, tension) curve, from (0, 0)
  double mbl = 0.0;                             ///< N: minimum breaking load
  double axial_damping = 0.0;                   ///< N s: tension per unit strain rate
  std::optional<double> axial_damping_ratio{};  ///< -: fraction of critical, replaces `axial_damping`
  double ei = 0.0;                              ///< N m^2: bending stiffness, 0 for wire rope
  double cd_normal = 1.2;                       ///< -: drag coefficient on the diameter, normal flow
  double cd_tangential = 0.008;                 ///< -: drag coefficient on the diameter, axial flow
  double ca_normal = 1.0;                       ///< -: added-mass coefficient, normal acceleration
  double ca_tangential = 0.0;                   ///< -: added-mass coefficient, axial acceleration

  /// Strain at which the effective tension reaches the minimum breaking load.
  [[nodiscard]] double breaking_strain() const;
  /// Displaced volume per unstretched metre [m^2].
  [[nodiscard]] double displaced_area() const;
};

}  // namespace seacable::model
