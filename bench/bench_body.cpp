// SPDX-License-Identifier: MIT
// Issue 18's performance target: a free 6-DOF body at the end of issue 3's 50-segment line against the
// point-mass payload it replaces, per step of either scheme (processor time, statics apart).
// Prints a table; run: build/bench/bench_body (or one run, for callgrind: see main)
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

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

/// Processor time of this process [s]: on a machine shared with other jobs, wall time measures their load
/// as much as this program.
double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

struct Timing {
  double per_step = 1e300, statics = 1e300;  ///< s, the fastest of the repeats
  double evaluations_per_step = 0;
};

/// One measurement of the cost of a step, as the difference of a run of 2 `duration` and one of
/// `duration` (statics, set-up and the ramp cancel); keeps the fastest in `timing`.
void time_steps(bool body, bool implicit, Timing& timing) {
  const waves::StillWater water;
  cable::SimulateOptions options;
  options.record_series = false;
  double cpu[2] = {0.0, 0.0};
  std::int64_t steps[2] = {0, 0}, evaluations[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    model::Model m = lift(body, implicit);
    m.simulation.duration *= 1 + k;
    const double start = cpu_seconds();
    const auto r = cable::simulate(m, water, options);
    cpu[k] = cpu_seconds() - start;
    if (r.status != cable::RunStatus::ok) {
      std::printf("run failed: %s\n", r.message.c_str());
      std::exit(1);
    }
    steps[k] = r.steps, evaluations[k] = r.evaluations;
    timing.statics = std::min(timing.statics, r.statics_wall_time);
  }
  const auto extra = static_cast<double>(steps[1] - steps[0]);
  timing.per_step = std::min(timing.per_step, (cpu[1] - cpu[0]) / extra);
  timing.evaluations_per_step = static_cast<double>(evaluations[1] - evaluations[0]) / extra;
}

}  // namespace

int main(int argc, char** argv) {
  // bench_body SCHEME PAYLOAD SECONDS (implicit|explicit, body|point): one run, nothing printed but its
  // steps, for an instruction count that a shared machine's load does not disturb, e.g.
  //   valgrind --tool=callgrind build/bench/bench_body implicit body 40   (minus the same at 20).
  if (argc == 4) {
    const bool implicit = std::string(argv[1]) == "implicit", body = std::string(argv[2]) == "body";
    model::Model m = lift(body, implicit);
    m.simulation.duration = std::atof(argv[3]);
    m.simulation.ramp = std::min(m.simulation.ramp, 0.5 * m.simulation.duration);
    cable::SimulateOptions options;
    options.record_series = false;
    const auto r = cable::simulate(m, waves::StillWater{}, options);
    std::printf("%lld steps, %lld evaluations\n", static_cast<long long>(r.steps),
                static_cast<long long>(r.evaluations));
    return r.status == cable::RunStatus::ok ? 0 : 1;
  }
  // The four cases in turn, seven times, each the fastest of its seven: a load that comes and goes on a
  // shared machine then meets them all alike.
  Timing timings[2][2];
  for (int repeat = 0; repeat < 7; ++repeat)
    for (const bool implicit : {false, true})
      for (const bool body : {false, true})
        time_steps(body, implicit, timings[implicit][body]);
  std::printf("%-10s %-12s %12s %14s %10s %12s\n", "scheme", "payload", "evals/step", "us per step", "ratio",
              "statics ms");
  for (const bool implicit : {false, true})
    for (const bool body : {false, true}) {
      const Timing& t = timings[implicit][body];
      std::printf("%-10s %-12s %12.3f %14.3f %10.3f %12.3f\n", implicit ? "implicit" : "explicit",
                  body ? "6-DOF body" : "point mass", t.evaluations_per_step, 1e6 * t.per_step,
                  t.per_step / timings[implicit][0].per_step, 1e3 * t.statics);
    }
  return 0;
}
