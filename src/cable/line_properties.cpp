// SPDX-License-Identifier: MIT
// Discretisation properties of lines.
#include "seacable/cable/line_properties.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace seacable::cable {
namespace {

/// The stiffness that sets the axial frequencies: EA, or for a tabulated line its stiffest slope, since the
/// stable step must hold at every tension the line can reach.
double stiffest_axial_stiffness(const model::LineType& type) {
  if (type.tension_strain.size() < 2) return type.ea;
  double k = 0.0;
  for (std::size_t i = 1; i < type.tension_strain.size(); ++i) {
    const auto [e0, t0] = type.tension_strain[i - 1];
    const auto [e1, t1] = type.tension_strain[i];
    k = std::max(k, (t1 - t0) / (e1 - e0));
  }
  return k;
}

}  // namespace

double axial_damping_coefficient(const model::LineType& type, double segment_length) {
  // A ratio of critical is the segment's: c = zeta l0 sqrt(EA m), as MoorDyn defines it (BA < 0 input),
  // so that every segment's axial mode is damped alike whatever the discretisation.
  if (type.axial_damping_ratio) {
    const double ea =
        type.tension_strain.size() >= 2 ? type.tension_strain[1][1] / type.tension_strain[1][0] : type.ea;
    return *type.axial_damping_ratio * segment_length * std::sqrt(ea * type.mass_per_length);
  }
  return type.axial_damping;
}

double damped_explicit_step_limit(double omega, double zeta) {
  // SymplecticEuler (symplectic_euler.cpp) takes the damping force at the OLD velocity:
  //   v' = v + dt (-omega^2 x - 2 zeta omega v),   x' = x + dt v'.
  // On one mode, with h = omega dt and y = v / omega, the step is the matrix
  //   [x'; y'] = [1 - h^2, h (1 - 2 zeta h); -h, 1 - 2 zeta h] [x; y],
  // with trace T = 2 - h^2 - 2 zeta h and determinant D = 1 - 2 zeta h. Its eigenvalues lie in the unit
  // disc iff (Jury) |D| < 1 and |T| < 1 + D: D < 1 holds for any damping, D > -1 needs zeta h < 1,
  // T < 1 + D is h^2 > 0, and -T < 1 + D is h^2 + 4 zeta h - 4 < 0, i.e.
  //   h < 2 (sqrt(1 + zeta^2) - zeta) = 2 / (sqrt(1 + zeta^2) + zeta),
  // which also implies zeta h < 1. At h just above it an eigenvalue leaves the disc through -1 (the
  // alternating mode flips sign every step and grows). zeta = 0 gives the central-difference 2 / omega.
  // In rates, omega^2 dt^2 + 2 beta dt < 4 with beta = 2 zeta omega: increasing in both omega and beta,
  // so bounds of the spectra of M^-1 K and M^-1 C give a safe step for every mode.
  return 2.0 / (omega * (std::sqrt(1.0 + zeta * zeta) + zeta));
}

LineProperties line_properties(const model::Model& model, const model::Line& line) {
  const model::LineType* type = model.find_line_type(line.line_type);
  if (type == nullptr)
    throw std::invalid_argument("line " + line.name + ": unknown line type " + line.line_type);
  const auto& env = model.environment;
  LineProperties p;
  p.wet_weight_per_length =
      (type->mass_per_length - env.water_density * type->displaced_area()) * env.gravity;
  p.wet_weight = p.wet_weight_per_length * line.length;
  p.segment_length = line.length / static_cast<double>(line.segments);
  p.axial_stiffness = stiffest_axial_stiffness(*type);
  p.segment_stiffness = p.axial_stiffness / p.segment_length;
  p.axial_wave_speed = std::sqrt(p.axial_stiffness / type->mass_per_length);
  // An interior node carries the mass of half of each neighbouring segment and is held by two springs of
  // stiffness k; the chain's spectrum is bounded by the alternating mode, omega = 2 sqrt(k / m_node).
  // Structural mass only: axial added mass is small, and leaving it out keeps the limit on the safe side.
  const double node_mass = type->mass_per_length * p.segment_length;
  p.highest_axial_frequency = 2.0 * std::sqrt(p.segment_stiffness / node_mass);
  // Bending adds the fourth-difference operator, whose rows sum to 16 EI / l^3 on a node of mass m l:
  // by Gershgorin the chain's spectrum is bounded by the sum of the two operators' bounds.
  const double bending = 16.0 * type->ei / (type->mass_per_length * std::pow(p.segment_length, 4));
  const double omega_max = std::sqrt(p.highest_axial_frequency * p.highest_axial_frequency + bending);
  // The axial damping c [N s] acts as a spring of c / l0 [N s/m] per segment on the relative velocity: its
  // rows have the stiffness's pattern, so the same Gershgorin bound gives the largest damping rate
  // beta = 4 (c / l0) / (m l0) of M^-1 C, and the damping ratio zeta = beta / (2 omega_max) at the top of
  // the spectrum. For c = zeta_in l0 sqrt(EA m) and no bending, zeta = zeta_in exactly (C is then
  // proportional to K, and the alternating mode is damped at the input ratio).
  const double beta = 4.0 * axial_damping_coefficient(*type, p.segment_length) /
                      (type->mass_per_length * p.segment_length * p.segment_length);
  p.highest_mode_damping_ratio = beta / (2.0 * omega_max);
  p.explicit_step_limit = damped_explicit_step_limit(omega_max, p.highest_mode_damping_ratio);
  p.breaking_strain = type->breaking_strain();
  return p;
}

double explicit_step_limit(const model::Model& model) {
  double dt = std::numeric_limits<double>::infinity();
  for (const auto& line : model.lines)
    dt = std::min(dt, line_properties(model, line).explicit_step_limit);
  return dt;
}

}  // namespace seacable::cable
