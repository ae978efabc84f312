// SPDX-License-Identifier: MIT
// Models with rigid bodies shared by the body tests: seed 004's platform on four cables.
#pragma once

#include <cmath>
#include <numbers>
#include <string>

#include "seacable/model/model.hpp"

namespace seacable::testing {

/// Seed 004's full-scale system (Cao et al. 2017, Sec. 4.1; shared/reference/seed-004-digest.md): a
/// 1.2e4 kg platform, inertia diag(1.4, 1.4, 0.8)e4 kg m^2, on four parallel vertical cables of 7.19 m,
/// 0.9753 kg/m, EA = 1.2e11 Pa x 2.01e-4 m^2, in air. The paper's attachment geometry is lost: the cables
/// hang at the corners of a 2 m x 2 m square (symmetric about both axes) from fixed points straight above.
/// The platform starts at its static height (each cable stretched by its quarter of the weight).
inline model::Model seed004_platform(std::int64_t segments = 4, double half_width = 1.0) {
  model::Model m;
  m.environment.water_depth = 100.0;
  m.environment.gravity = 9.81;
  const double area = 2.01e-4, ea = 1.2e11 * area, length = 7.19, mass = 1.2e4;
  m.line_types.push_back({.name = "cable",
                          .diameter = std::sqrt(4.0 * area / std::numbers::pi),
                          .mass_per_length = 0.9753,
                          .ea = ea,
                          .mbl = 2.0e5,
                          .cd_normal = 0.0,
                          .cd_tangential = 0.0,
                          .ca_normal = 0.0});
  const double stretched = length * (1.0 + (mass * 9.81 / 4.0 + 0.5 * 0.9753 * length * 9.81) / ea);
  model::Body platform{.name = "platform",
                       .kind = model::BodyKind::free,
                       .position = {0, 0, 10.0},
                       .mass = mass,
                       .inertia = {1.4e4, 1.4e4, 0.8e4}};
  const double h = half_width;
  const double corners[4][2] = {{h, h}, {-h, h}, {-h, -h}, {h, -h}};
  for (int k = 0; k < 4; ++k) {
    const std::string c = "corner_" + std::to_string(k + 1), top = "sheave_" + std::to_string(k + 1);
    platform.connections.push_back({.name = c, .position = {corners[k][0], corners[k][1], 0.0}});
    m.points.push_back({.name = top,
                        .kind = model::PointKind::fixed,
                        .position = {corners[k][0], corners[k][1], 10.0 + stretched}});
    m.lines.push_back({.name = "cable_" + std::to_string(k + 1),
                       .line_type = "cable",
                       .end_a = "platform." + c,
                       .end_b = top,
                       .length = length,
                       .segments = segments});
  }
  m.bodies.push_back(platform);
  m.simulation = {.duration = 10.0, .integrator = model::Integrator::explicit_, .output_interval = 0.01};
  return m;
}

}  // namespace seacable::testing
