// SPDX-License-Identifier: MIT
// Issue 18's performance target: a free 6-DOF body at the end of issue 3's 50-segment line against the
// point-mass payload it replaces, per step of either scheme.
// Prints a table; run: build/bench/bench_body
#include <algorithm>
#include <cstdio>

#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using namespace seacable;

namespace {

/// A 5 t payload on 110 m of issue 3's wire (50 segments) below a crane tip heaved 1 m at 8 s, as a point
/// mass or as a rigid body of the same mass, added mass and drag.
model::Model lift(bool body, bool implicit) {
  model::Model m;
  m.environment.water_depth = 300.0;
  m.line_types.push_back({.name = "wire",
                          .diameter = 0.047,
                          .mass_per_length = 7.2,
                          .ea = 1.5701e7,
                          .mbl = 2.0e6,
                          .cd_normal = 1.2,
                          .cd_tangential = 0.008,
                          .ca_normal = 1.0});
  m.points.push_back({.name = "tip",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, 5},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 1.0}, .period = 8.0}});
  std::string end = "payload";
  if (body) {
    model::Body b{.name = "unit",
                  .kind = model::BodyKind::free,
                  .position = {0, 0, -105.5},
                  .mass = 5000.0,
                  .inertia = {4000.0, 4000.0, 3000.0},
                  .volume = 1.0,
                  .centre_of_buoyancy = Eigen::Vector3d(0, 0, 0.2),
                  .added_mass = {3000, 3000, 5000, 1000, 1000, 500},
                  .drag_area = {2, 2, 3}};
    b.connections.push_back({.name = "lift", .position = {0, 0, 1.0}});
    m.bodies.push_back(b);
    end = "unit.lift";
  } else {
    m.points.push_back({.name = "payload",
                        .kind = model::PointKind::free,
                        .position = {0, 0, -105},
                        .mass = 5000.0,
                        .volume = 1.0,
                        .added_mass = {3000, 3000, 5000},
                        .drag_area = {2, 2, 3}});
  }
  m.lines.push_back(
      {.name = "wire", .line_type = "wire", .end_a = end, .end_b = "tip", .length = 110.0, .segments = 50});
  m.simulation = {.duration = 20.0,
                  .time_step = implicit ? 0.01 : 2e-4,
                  .integrator = implicit ? model::Integrator::implicit : model::Integrator::explicit_,
                  .ramp = 8.0,
                  .output_interval = 0.1};
  return m;
}

}  // namespace

int main() {
  const waves::StillWater water;
  cable::SimulateOptions options;
  options.record_series = false;
  std::printf("%-10s %-12s %8s %14s %10s\n", "scheme", "payload", "steps", "us per step", "ratio");
  for (const bool implicit : {false, true}) {
    double reference = 0.0;
    for (const bool body : {false, true}) {
      double best = 1e300;
      std::int64_t steps = 0;
      // The fastest of three: the least disturbed by the machine.
      for (int repeat = 0; repeat < 3; ++repeat) {
        const auto r = cable::simulate(lift(body, implicit), water, options);
        if (r.status != cable::RunStatus::ok) {
          std::printf("run failed: %s\n", r.message.c_str());
          return 1;
        }
        steps = r.steps;
        best = std::min(best, r.wall_time / static_cast<double>(r.steps));
      }
      if (!body) reference = best;
      std::printf("%-10s %-12s %8lld %14.3f %10.3f\n", implicit ? "implicit" : "explicit",
                  body ? "6-DOF body" : "point mass", static_cast<long long>(steps), 1e6 * best,
                  best / reference);
    }
  }
  return 0;
}
