// SPDX-License-Identifier: MIT
// Drum, motor, brake and drive control of a winch.
#include "seacable/winch/drum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seacable::winch {
namespace {

/// Line speed below which a drum asked to stop is taken as stopped and the brake engages [m/s].
constexpr double stop_speed = 1e-3;
/// Length error below which length control holds [m].
constexpr double length_tolerance = 1e-3;

double sign(double x) {
  return x > 0.0 ? 1.0 : (x < 0.0 ? -1.0 : 0.0);
}

}  // namespace

Drum::Drum(const model::Winch& winch, double wire_diameter, double initial_length)
    : w_(winch),
      wire_diameter_(wire_diameter),
      initial_length_(initial_length),
      inertia_(winch.drum_side_inertia()),
      length_(initial_length) {}

double Drum::radius() const noexcept {
  if (!(w_.drum_width > 0.0)) return w_.drum_radius;
  // The spooled wire fills the annulus between the flanges: pi (r^2 - r0^2) w = S d^2 (square packing),
  // a continuous stand-in for the layer-by-layer radius, exact at the middle of each layer on average.
  const double spooled = std::max(0.0, w_.spooled_length - (length_ - initial_length_));
  return std::sqrt(w_.drum_radius * w_.drum_radius +
                   spooled * wire_diameter_ * wire_diameter_ / (std::numbers::pi * w_.drum_width));
}

double Drum::motor_power() const noexcept {
  return motor_torque_ * w_.gear_ratio * omega_;
}

double Drum::stable_step(double segment_stiffness) const noexcept {
  const double r = radius();
  return std::sqrt(inertia_ / (r * r * segment_stiffness));
}

double Drum::reference_speed(double t) const {
  if (w_.control == model::WinchControl::active) return external_reference_;
  if (t < w_.start_time) return 0.0;
  const double ramp = w_.acceleration * (t - w_.start_time);
  if (w_.control == model::WinchControl::length) {
    const double error = *w_.target_length - length_;
    if (std::abs(error) < length_tolerance) return 0.0;
    return sign(error) *
           std::min({std::abs(w_.speed), ramp, std::sqrt(2.0 * w_.acceleration * std::abs(error))});
  }
  if (stopped_) return 0.0;
  double magnitude = std::min(std::abs(w_.speed), ramp);
  if (w_.final_length) {
    const double remaining = (*w_.final_length - length_) * sign(w_.speed);
    if (remaining <= 0.0) return 0.0;
    // Decelerate at the same rate so as to arrive at the final length at rest.
    magnitude = std::min(magnitude, std::sqrt(2.0 * w_.acceleration * remaining));
  }
  return sign(w_.speed) * magnitude;
}

double Drum::speed_loop_torque(double omega_ref, double alpha_ref, double tension, double dt) const {
  // Load feed-forward (the measured tension) plus a proportional speed loop, its gain taken implicitly
  // (backward Euler) so that any step is stable: unsaturated, the drum then follows omega_ref exactly.
  const double gain = w_.speed_loop_bandwidth / (1.0 + w_.speed_loop_bandwidth * dt);
  return -radius() * tension + inertia_ * (alpha_ref + gain * (omega_ref - omega_));
}

double Drum::limited_drive(double wanted, double tension, double dt) {
  const double to_drum = w_.efficiency * w_.gear_ratio;
  double motor = std::clamp(wanted / to_drum, -w_.max_torque, w_.max_torque);
  if (w_.max_power) {
    // The power limit holds at the end of the step, where the speed the torque produces is reached: a
    // few fixed-point passes on tau = P / (G |w(tau)|), each lowering |tau|.
    for (int pass = 0; pass < 4; ++pass) {
      const double end_speed =
          std::abs(w_.gear_ratio * (omega_ + dt * (radius() * tension + to_drum * motor) / inertia_));
      const double start_speed = std::abs(w_.gear_ratio * omega_);
      const double speed = std::max(start_speed, end_speed);
      if (speed * std::abs(motor) <= *w_.max_power) break;
      motor = sign(motor) * *w_.max_power / speed;
    }
  }
  motor_torque_ = motor;
  return to_drum * motor;
}

void Drum::step(double t, double dt, double tension) {
  length_ += line_speed() * dt;  // what the cable did over the step
  const double r = radius();
  const double omega_limit = w_.max_speed / w_.gear_ratio;
  double reference = 0.0;
  double drive = 0.0;
  if (w_.control == model::WinchControl::tension) {
    const double deviation = tension - *w_.tension;
    if (braked_ && std::abs(deviation) > w_.tension_deadband) braked_ = false;
    if (!braked_) {
      // Constant-torque drive for the set tension; at the speed limit the speed loop takes over.
      const double wanted = std::abs(omega_) >= omega_limit
                                ? speed_loop_torque(sign(omega_) * omega_limit, 0.0, tension, dt)
                                : -r * *w_.tension;
      drive = limited_drive(wanted, tension, dt);
      const double next = omega_ + dt * (r * tension + drive) / inertia_;
      // Back within the deadband, the drum is held at the instant it comes to rest.
      if (std::abs(deviation) <= w_.tension_deadband && next * omega_ <= 0.0) {
        omega_ = 0.0;
        braked_ = true;
        return;
      }
      omega_ = next;
    }
  } else {
    reference = reference_speed(t);
    if (w_.control == model::WinchControl::speed && w_.final_length && t >= w_.start_time &&
        (*w_.final_length - length_) * sign(w_.speed) <= 0.0)
      stopped_ = true;
    if (reference != 0.0 || w_.control == model::WinchControl::active)
      braked_ = false;
    else if (std::abs(line_speed()) < stop_speed)
      braked_ = true;
    if (!braked_) {
      const double clamped = std::clamp(reference / r, -omega_limit, omega_limit);
      const double alpha_ref = clamped == reference / r ? (reference - previous_reference_) / (dt * r) : 0.0;
      drive = limited_drive(speed_loop_torque(clamped, alpha_ref, tension, dt), tension, dt);
      omega_ += dt * (r * tension + drive) / inertia_;
    }
  }
  previous_reference_ = reference;
  if (!braked_) return;
  if (w_.brake_torque > 0.0) {
    // Motor off; the brake is Coulomb friction, taken implicitly: it stops the drum within the step
    // rather than reversing it, and holds it while the line's torque stays below the brake torque.
    motor_torque_ = 0.0;
    const double free = omega_ + dt * r * tension / inertia_;
    const double grip = dt * w_.brake_torque / inertia_;
    omega_ = std::abs(free) <= grip ? 0.0 : free - sign(free) * grip;
  } else {
    drive = limited_drive(speed_loop_torque(0.0, 0.0, tension, dt), tension, dt);
    omega_ += dt * (r * tension + drive) / inertia_;
  }
}

}  // namespace seacable::winch
