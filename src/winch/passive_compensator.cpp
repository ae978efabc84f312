// SPDX-License-Identifier: MIT
// Gas spring, damping, friction and end stops of a passive heave compensator.
#include "seacable/winch/passive_compensator.hpp"

#include <algorithm>
#include <cmath>

namespace seacable::winch {

PassiveCompensator::PassiveCompensator(const model::Compensator& c, double static_tension, double gravity)
    : c_(c), gravity_(gravity) {
  // p(s0) A = T + m_p g: V(s0) = V0 (p0 / p_w)^(1/n), held within the stroke (on an end stop otherwise).
  const double working = (static_tension + c.piston_mass * gravity) / c.piston_area;
  const double volume =
      c.accumulator_volume * std::pow(c.precharge_pressure / working, 1.0 / c.polytropic_exponent);
  s0_ = std::clamp((c.accumulator_volume - volume) / c.piston_area, 0.0, c.stroke);
  stroke_ = s0_;
}

double PassiveCompensator::gas_force(double s) const {
  // Beyond the end stops the gas sees the stop's stroke: the stops carry the rest.
  const double v = c_.accumulator_volume - c_.piston_area * std::clamp(s, 0.0, c_.stroke);
  return c_.precharge_pressure * std::pow(c_.accumulator_volume / v, c_.polytropic_exponent) * c_.piston_area;
}

double PassiveCompensator::linear_stiffness() const {
  const double v = c_.accumulator_volume - c_.piston_area * s0_;
  return c_.polytropic_exponent * gas_force(s0_) * c_.piston_area / v;
}

double PassiveCompensator::stable_step(double segment_stiffness) const noexcept {
  return std::sqrt(c_.piston_mass / (segment_stiffness + c_.end_stop_stiffness));
}

bool PassiveCompensator::step(double dt, double tension, double tip_velocity) {
  stroke_ += stroke_rate_ * dt;  // what the cable's line length did over the step
  double stop = 0.0;
  if (stroke_ < 0.0) stop = c_.end_stop_stiffness * stroke_;  // rod fully out: pushes the piston down
  if (stroke_ > c_.stroke) stop = c_.end_stop_stiffness * (stroke_ - c_.stroke);  // bottomed: pushes up
  const bool contact = stop != 0.0;
  const bool hit = contact && !contact_;
  contact_ = contact;
  // Damping c (v_tip - w') implicit in the new piston speed w'.
  const double force = gas_force(stroke_) + stop - tension - c_.piston_mass * gravity_;
  const double mass = c_.piston_mass + c_.damping * dt;
  const double w_free = (c_.piston_mass * piston_speed_ + dt * (force + c_.damping * tip_velocity)) / mass;
  // Coulomb friction of the seals, implicit: it stops the relative sliding within the step rather than
  // reversing it.
  const double slide = tip_velocity - w_free;
  const double grip = dt * c_.friction / mass;
  const double rate = std::abs(slide) <= grip ? 0.0 : slide - std::copysign(grip, slide);
  piston_speed_ = tip_velocity - rate;
  stroke_rate_ = rate;
  return hit;
}

}  // namespace seacable::winch
