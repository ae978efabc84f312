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
  p.explicit_step_limit = 2.0 / std::sqrt(p.highest_axial_frequency * p.highest_axial_frequency + bending);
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
