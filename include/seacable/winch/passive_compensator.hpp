// SPDX-License-Identifier: MIT
// A passive heave compensator: piston on a gas accumulator carrying the line's end B below the crane tip.
#pragma once

#include "seacable/model/compensator.hpp"

namespace seacable::winch {

/// The piston's absolute vertical speed w is the state, with the stroke s (> 0 compressing the gas):
///   m_p dw/dt = p(s) A + c ds/dt + F_f(ds/dt) + F_stop(s) - T - m_p g,   ds/dt = v_tip - w,
///   p(s) = p0 (V0 / (V0 - A s))^n,
/// T the line tension at end B (the line taken as vertical there). The stroke lengthens the line between
/// tip and load by s - s0, s0 the static stroke, through the same variable length as a winch. Integrated
/// staggered with the cable like a drum: the damping and the friction implicitly, the rest explicitly.
class PassiveCompensator {
 public:
  /// `static_tension` [N]: the line tension at end B in statics, which sets the static stroke s0.
  PassiveCompensator(const model::Compensator& c, double static_tension, double gravity);

  [[nodiscard]] double stroke() const noexcept { return stroke_; }            ///< m
  [[nodiscard]] double static_stroke() const noexcept { return s0_; }         ///< m
  [[nodiscard]] double stroke_rate() const noexcept { return stroke_rate_; }  ///< m/s
  [[nodiscard]] bool in_contact() const noexcept { return contact_; }
  /// Gas force on the piston at stroke s [N].
  [[nodiscard]] double gas_force(double s) const;
  /// k = n p A^2 / V at the static stroke [N/m]: the linearised gas spring (for checks only).
  [[nodiscard]] double linear_stiffness() const;

  /// Advances by dt: the stroke by its rate (as the cable's line length did), then the piston under
  /// `tension` [N] at the end of the step, with the crane tip's vertical speed `tip_velocity` [m/s].
  /// Returns true when the piston has just hit an end stop.
  bool step(double dt, double tension, double tip_velocity);

  /// Longest step at which the explicit coupling with the line's end segment of stiffness k [N/m] (and the
  /// end stops) is stable with margin: sqrt(m_p / (k + k_stop)) [s].
  [[nodiscard]] double stable_step(double segment_stiffness) const noexcept;

 private:
  model::Compensator c_;
  double gravity_;
  double s0_ = 0.0;
  double stroke_ = 0.0;
  double stroke_rate_ = 0.0;
  double piston_speed_ = 0.0;  ///< m/s: absolute, up
  bool contact_ = false;
};

}  // namespace seacable::winch
