// SPDX-License-Identifier: MIT
// A winch as a machine: drum, gearbox, motor and brake at a line's end B, and how it is controlled.
#pragma once

#include <limits>
#include <optional>

namespace seacable::model {

/// What the winch drive follows.
enum class WinchControl {
  speed,    ///< a payout speed profile: ramp at `acceleration` to `speed`, stop at `final_length`
  length,   ///< drive the line to `target_length` and hold it there (trapezoidal approach)
  tension,  ///< constant tension: torque set to `tension`, the drum held while within the deadband
};

/// A drum winch at end B of a line. Payout (positive line speed) turns the drum one way, haul-in the other;
/// the line tension at end B loads the drum: J dw/dt = r T + eta G tau_motor - brake.
struct Winch {
  double drum_radius = std::numeric_limits<double>::quiet_NaN();  ///< m: of the wire on the empty drum
  double drum_width = 0.0;      ///< m: between the flanges; > 0 makes the radius grow with the spooled wire
  double spooled_length = 0.0;  ///< m: wire on the drum at the start (with drum_width: sets the radius)
  double drum_inertia = std::numeric_limits<double>::quiet_NaN();  ///< kg m^2: drum and its shaft
  double motor_inertia = 0.0;  ///< kg m^2: motor rotor, reflected to the drum by gear_ratio^2
  double gear_ratio = 1.0;     ///< -: motor turns per drum turn
  double efficiency = 1.0;     ///< -: of the gearbox, in (0, 1]
  double max_torque = std::numeric_limits<double>::quiet_NaN();  ///< N m: motor torque limit
  double max_speed = std::numeric_limits<double>::quiet_NaN();   ///< rad/s: motor speed limit
  std::optional<double> max_power{};  ///< W: motor power limit; none = torque and speed limits only
  double brake_torque = 0.0;          ///< N m at the drum: holding brake; 0 = the motor holds
  double speed_loop_bandwidth = 5.0;  ///< rad/s: of the drive's speed loop

  WinchControl control = WinchControl::speed;
  double speed = 0.0;                     ///< m/s: profile speed (speed); largest approach speed (length)
  double acceleration = 0.5;              ///< m/s^2: ramp of the speed profile
  double start_time = 0.0;                ///< s: when the drive starts following the profile
  std::optional<double> final_length{};   ///< m: speed mode stops at this line length
  std::optional<double> target_length{};  ///< m: length mode's target
  std::optional<double> tension{};        ///< N: tension mode's set tension at end B
  double tension_deadband = 0.0;          ///< N: half-width of the band in which the drum is held

  /// Inertia of drum and motor as seen at the drum [kg m^2].
  [[nodiscard]] double drum_side_inertia() const noexcept {
    return drum_inertia + gear_ratio * gear_ratio * motor_inertia;
  }
};

}  // namespace seacable::model
