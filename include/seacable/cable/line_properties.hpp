// SPDX-License-Identifier: MIT
// Per-line quantities of the lumped-mass discretisation that an engineer checks before a run: wet weight,
// segment stiffness, the highest axial frequency of the node chain and the explicit step it allows.
#pragma once

#include <vector>

#include "seacable/model/model.hpp"

namespace seacable::cable {

struct LineProperties {
  double wet_weight_per_length = 0.0;    ///< N/m: (mass_per_length - rho A) g; negative = buoyant
  double wet_weight = 0.0;               ///< N: over the unstretched length
  double segment_length = 0.0;           ///< m: unstretched, length / segments
  double axial_stiffness = 0.0;          ///< N: EA, or the initial slope of the tension-strain curve
  double segment_stiffness = 0.0;        ///< N/m: EA / segment_length
  double axial_wave_speed = 0.0;         ///< m/s: sqrt(EA / mass_per_length)
  double highest_axial_frequency = 0.0;  ///< rad/s: 2 sqrt(k / m_node), the top of the chain's spectrum
  /// -: damping ratio of the axial damping at the top of the spectrum (the input ratio for a line
  /// without bending; 0 without damping)
  double highest_mode_damping_ratio = 0.0;
  /// s: the symplectic-Euler limit 2 (sqrt(1 + zeta^2) - zeta) / omega_max, with omega_max from the axial
  /// and bending stiffness and zeta = highest_mode_damping_ratio; segment length / axial wave speed for an
  /// undamped wire
  double explicit_step_limit = 0.0;
  double breaking_strain = 0.0;  ///< -: strain at the minimum breaking load
};

/// The axial damping coefficient c of a segment of unstretched length `segment_length` [N s]: the type's
/// `axial_damping`, or from `axial_damping_ratio` zeta, c = zeta l0 sqrt(EA m) (EA: the first slope).
[[nodiscard]] double axial_damping_coefficient(const model::LineType& type, double segment_length);

/// The largest stable step of symplectic Euler (damping at the old velocity) on a mode of angular
/// frequency omega [rad/s] and damping ratio zeta [-]: 2 (sqrt(1 + zeta^2) - zeta) / omega [s].
[[nodiscard]] double damped_explicit_step_limit(double omega, double zeta);

/// The properties of `line` in `model` (whose names must resolve: a model passed by model::check).
[[nodiscard]] LineProperties line_properties(const model::Model& model, const model::Line& line);

/// The largest stable step of an explicit run of the whole model: the smallest line limit [s].
[[nodiscard]] double explicit_step_limit(const model::Model& model);

}  // namespace seacable::cable
