// SPDX-License-Identifier: MIT
// A passive heave compensator: a hydraulic cylinder on a gas accumulator between crane tip and cable.
#pragma once

#include <limits>
#include <string>

namespace seacable::model {

/// A vertical cylinder at end B of a line, the line hung off its rod: the line tension compresses the gas
/// through the piston, and the stroke s (> 0 compressing) lengthens the line between crane tip and load.
/// Gas: p (V0 - A s)^n = p0 V0^n, with V0 the gas volume at s = 0 (rod fully out) at pre-charge p0.
struct Compensator {
  std::string line{};                                             ///< name of the line whose end B it carries
  double piston_area = std::numeric_limits<double>::quiet_NaN();  ///< m^2
  double accumulator_volume = std::numeric_limits<double>::quiet_NaN();  ///< m^3: gas volume at s = 0
  double precharge_pressure = std::numeric_limits<double>::quiet_NaN();  ///< Pa: gas pressure at s = 0
  double polytropic_exponent = 1.3;                          ///< -: 1 isothermal, 1.4 adiabatic (nitrogen)
  double stroke = std::numeric_limits<double>::quiet_NaN();  ///< m: usable stroke, s in [0, stroke]
  double piston_mass = 500.0;                                ///< kg: piston, rod and sheave moving together
  double damping = 0.0;                                      ///< N s/m: viscous (orifice, linearised)
  double friction = 0.0;                                     ///< N: Coulomb friction of seals
  double end_stop_stiffness = 1.0e7;                         ///< N/m: contact stiffness at either end
};

}  // namespace seacable::model
