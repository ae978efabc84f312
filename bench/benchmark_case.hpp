// SPDX-License-Identifier: MIT
// Issue 3's reference benchmark case, shared by bench_cable and bench_sea so that both measure the same
// run: a 110 m steel wire from an anchor at (-50, 0, -100) to a fairlead at (0, 0, -5) in 100 m of water,
// the fairlead heaved 1 m at 8 s.
#pragma once

#include <cstdint>
#include <optional>

#include "seacable/model/model.hpp"

namespace seacable::bench {

inline model::Model benchmark_case(std::int64_t segments, model::Integrator integrator,
                                   std::optional<double> dt, double duration) {
  model::Model m;
  m.title = "bench: 110 m wire, heaved fairlead";
  m.environment.water_depth = 100.0;
  m.line_types.push_back({.name = "wire",
                          .diameter = 0.047,
                          .mass_per_length = 7.2,
                          .ea = 1.5701e7,
                          .mbl = 2.0e6,
                          .cd_normal = 1.2,
                          .cd_tangential = 0.008,
                          .ca_normal = 1.0});
  m.points.push_back({.name = "anchor", .kind = model::PointKind::fixed, .position = {-50, 0, -100}});
  m.points.push_back({.name = "fairlead",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, -5},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 1.0}, .period = 8.0}});
  m.lines.push_back({.name = "line",
                     .line_type = "wire",
                     .end_a = "anchor",
                     .end_b = "fairlead",
                     .length = 110.0,
                     .segments = segments});
  m.simulation = {
      .duration = duration, .time_step = dt, .integrator = integrator, .ramp = 16.0, .output_interval = 0.1};
  return m;
}

}  // namespace seacable::bench
