// SPDX-License-Identifier: MIT
// The dynamics of a winch drum driven by a geared motor, with its brake and its drive's control law.
#pragma once

#include "seacable/model/winch.hpp"

namespace seacable::winch {

/// One drum, integrated step by step alongside the cable (a staggered scheme): over a cable step the line
/// pays out at line_speed() (constant), then step() advances the drum with the line tension at the end of
/// that step,
///   J_eff dw/dt = r T + eta G tau_m - brake,   J_eff = J_drum + G^2 J_motor,
/// w the drum speed (> 0 pays out), r the radius of the wire on the drum, T the line tension at the drum,
/// tau_m the motor torque within its torque, speed and power limits. Speed and length control use the
/// drive's speed loop with the measured tension as load feed-forward, so that the line stiffness does not
/// enter its stability; tension control sets the torque and is explicit in T (see stable_step()).
class Drum {
 public:
  /// `wire_diameter` sets the growth of the radius with layers; `initial_length` is the line's length.
  Drum(const model::Winch& winch, double wire_diameter, double initial_length);

  /// Line speed over the next cable step [m/s]: r w, > 0 paying out.
  [[nodiscard]] double line_speed() const noexcept { return radius() * omega_; }
  /// Unstretched length of the line [m].
  [[nodiscard]] double length() const noexcept { return length_; }
  /// Radius of the wire on the drum at the present spooled length [m].
  [[nodiscard]] double radius() const noexcept;
  [[nodiscard]] double drum_speed() const noexcept { return omega_; }           ///< rad/s
  [[nodiscard]] double motor_torque() const noexcept { return motor_torque_; }  ///< N m
  /// Motor shaft power [W]: > 0 when the motor drives, < 0 when the load drives it (lowering).
  [[nodiscard]] double motor_power() const noexcept;
  [[nodiscard]] bool braked() const noexcept { return braked_; }
  /// Active control: the line speed the drive follows from the next step [m/s] (the heave controller's).
  void set_reference(double line_speed) noexcept { external_reference_ = line_speed; }

  /// Advances the drum by dt to time t: the line length by line_speed() dt (as the cable step did), then
  /// the drum speed under `tension`, the line tension at end B at time t [N].
  void step(double t, double dt, double tension);

  /// The longest step at which the explicit tension coupling is stable with margin, for a line end
  /// segment of axial stiffness `segment_stiffness` [N/m]: sqrt(J_eff / (r^2 k)) [s], half of the
  /// symplectic Euler limit 2 / omega of the drum on that spring.
  [[nodiscard]] double stable_step(double segment_stiffness) const noexcept;

 private:
  /// The line speed the profile asks for at time t and length L [m/s].
  [[nodiscard]] double reference_speed(double t) const;
  /// Drum torque of the speed loop towards `omega_ref` with reference acceleration `alpha_ref` [N m].
  [[nodiscard]] double speed_loop_torque(double omega_ref, double alpha_ref, double tension, double dt) const;
  /// The drum torque the motor can give for a wanted drum torque, within its torque and power limits
  /// over the coming step of dt under `tension`; sets motor_torque_.
  double limited_drive(double wanted, double tension, double dt);

  model::Winch w_;
  double wire_diameter_;
  double initial_length_;
  double inertia_;
  double length_;
  double omega_ = 0.0;
  double motor_torque_ = 0.0;
  double previous_reference_ =
      0.0;                ///< m/s: the profile's speed at the last step (acceleration feed-forward)
  bool braked_ = true;    ///< held by the brake (or, without one, by the speed loop at zero)
  bool stopped_ = false;  ///< speed control: the final length has been reached
  double external_reference_ = 0.0;  ///< m/s: active control's line speed
};

}  // namespace seacable::winch
