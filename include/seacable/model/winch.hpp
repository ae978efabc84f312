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
  active,   ///< active heave compensation by `controller`
};

enum class ControlLaw {
  pid,  ///< PID on the payload heave
  lqr,  ///< linear-quadratic regulator on a fitted second-order model (Huang 1992, Ch.6)
};

/// Active heave compensation through the winch. The law gives a commanded payout u0 [m] (> 0 pays out,
/// lowering the payload) from the payload's heave z (up, from its static position) and, fed forward, the
/// crane tip's heave z_t; the winch follows it as a first-order lag of `bandwidth` K (Huang's winch model
/// u' = K (u0 - u)), after the `delay`:
///   line speed v = K (u0(t - delay) - u) + feed_forward z_t'(t - delay), within the winch's limits and
///   `max_acceleration`.
/// PID: u0 = kp z + ki int z + kd z' + feed_forward z_t. LQR: u0 = -G X, G from the Riccati equation of
/// a z'' + b z' + z = z_t - u, u' = K (u0 - u), X = [z, z', u] (and, with a delay, the two states of its
/// second-order Pade model, as in Huang's Eq 6.14), cost int (q_heave z^2 + q_velocity z'^2 + q_payout u^2
/// + r u0^2) dt.
struct HeaveController {
  ControlLaw law = ControlLaw::pid;
  double kp = 0.0, ki = 0.0, kd = 0.0;       ///< m/m, m/(m s), m s/m
  double feed_forward = 0.0;                 ///< -: share of the crane tip's heave fed forward, in [0, 1]
  double bandwidth = 5.0;                    ///< rad/s: K of the winch lag
  double delay = 0.0;                        ///< s: sensor and actuator delay of the command
  std::optional<double> max_acceleration{};  ///< m/s^2: of the commanded line speed
  double model_a = std::numeric_limits<double>::quiet_NaN();  ///< s^2: LQR model's a = (M + mL/3) / k
  double model_b = std::numeric_limits<double>::quiet_NaN();  ///< s: LQR model's b
  double q_heave = 1.0;                                       ///< 1/m^2 s: LQR weight of the heave
  double q_velocity = 0.0;                                    ///< s/m^2: of the heave velocity
  double q_payout = 0.0;                                      ///< 1/m^2 s: of the payout
  double r = 1e-3;                                            ///< 1/m^2 s: of the command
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
  std::optional<HeaveController> controller{};  ///< active control's law

  /// Inertia of drum and motor as seen at the drum [kg m^2].
  [[nodiscard]] double drum_side_inertia() const noexcept {
    return drum_inertia + gear_ratio * gear_ratio * motor_inertia;
  }
};

}  // namespace seacable::model
