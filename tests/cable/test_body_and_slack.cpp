// SPDX-License-Identifier: MIT
// A falling body's terminal velocity, and slack and snap under large heave (issue 3, validations 6 and 10).
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "cable_test_support.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

TEST_CASE("a body released in still water reaches sqrt(2 W_wet / (rho Cd A))", "[cable][dynamics]") {
  // Issue 3, validation 6: within 0.5 %. The body hangs on a 1000 m line of negligible mass that stays
  // slack during the fall, so only the body's weight, buoyancy, added mass and drag act on it.
  model::Model m;
  m.environment.water_depth = 2000.0;
  m.line_types.push_back(
      {.name = "thread", .diameter = 1e-4, .mass_per_length = 1e-3, .ea = 1e5, .mbl = 1e3});
  m.points.push_back({.name = "top", .kind = model::PointKind::fixed, .position = {0, 0, -5}});
  m.points.push_back({.name = "body",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -10},
                      .mass = 5000.0,
                      .volume = 0.8,
                      .added_mass = {6000, 6000, 8000},
                      .drag_area = {4, 4, 6},
                      .cd = {1, 1, 1}});
  m.lines.push_back({.name = "thread",
                     .line_type = "thread",
                     .end_a = "body",
                     .end_b = "top",
                     .length = 1000.0,
                     .segments = 10});
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  cable::GeneralisedAlpha integrator(system, 0.0);
  cable::MotionState s{0.0, system.initial_positions(), Eigen::Matrix3Xd::Zero(3, system.free_count()),
                       Eigen::Matrix3Xd::Zero(3, system.free_count())};
  cable::Loads loads = system.make_loads();
  const double g = m.environment.gravity, rho = m.environment.water_density;
  const double weight = (5000.0 - rho * 0.8) * g;
  const double terminal = std::sqrt(2.0 * weight / (rho * 1.0 * 6.0));
  // v(t) = v_t tanh(g_eff t / v_t), g_eff = W / (M + Ma): after 20 s the body is within 1e-12 of v_t.
  for (int k = 0; k < 2000; ++k)
    integrator.step(system, s, 0.01, loads);
  CHECK(loads.tension.maxCoeff() == 0.0);  // the line never pulled
  CHECK_THAT(-s.v(2, 0), WithinRel(terminal, 5e-3));
  CHECK_THAT(-s.v(2, 0), WithinRel(terminal, 1e-4));  // what the scheme actually achieves
}

TEST_CASE("large heave on a light payload: slack and snap are counted, tension is never negative",
          "[cable][dynamics]") {
  model::Model m;
  m.environment.water_depth = 200.0;
  m.line_types.push_back(testing::wire(1.2, 0.008));
  m.points.push_back({.name = "tip",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, 5},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 2.0}, .period = 4.0}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -45},
                      .mass = 200.0,
                      .volume = 0.1,
                      .added_mass = {200, 200, 200},
                      .drag_area = {0.5, 0.5, 0.5}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = 50.0,
                     .segments = 20});
  m.simulation = {
      .duration = 40.0, .integrator = model::Integrator::implicit, .ramp = 8.0, .output_interval = 0.02};
  const waves::StillWater water;
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  // The tip's downward acceleration, 2 (2 pi / 4)^2 = 4.9 m/s^2, exceeds what the payload's wet weight can
  // give it against its added mass, W / (M + Ma) = 2.4 m/s^2: the wire must go slack every cycle.
  // The metrics against the recorded tensions: the step is the output interval, so the record holds every
  // state the metrics saw. A snap is a sample with every segment taut after one with a slack segment.
  REQUIRE(r.time_step == m.simulation.output_interval);
  const auto& tension = r.series.tension;
  std::vector<double> snaps;
  double slack_samples = 0.0, samples = 0.0;
  bool was_slack = false;
  for (Eigen::Index i = 0; i < tension.rows(); ++i) {
    const double t = r.series.time[static_cast<std::size_t>(i)];
    const bool slack = tension.row(i).minCoeff() <= 0.0;
    if (t > m.simulation.ramp) {
      samples += 1.0, slack_samples += slack ? 1.0 : 0.0;
      if (was_slack && !slack) snaps.push_back(t);
    }
    was_slack = slack;
  }
  INFO("snaps after the ramp at " << Catch::Detail::stringify(snaps) << "; slack share "
                                  << r.metrics.slack_time_fraction);
  CHECK(r.metrics.snap_count == static_cast<std::int64_t>(snaps.size()));
  CHECK_THAT(r.metrics.slack_time_fraction, WithinAbs(slack_samples / samples, 1.0 / samples));
  // Slack every cycle: the payload, thrown up by each snap, falls back slower than the wire, and the
  // wire re-tensions once or twice more before the tip rises again (measured: 20 snaps in 9 bursts, slack
  // share 0.91). The first snap of each burst (more than half a period after the one before) comes once
  // per forced cycle: 32 s / 4 s = 8 cycles after the ramp, 8 or 9 bursts as the window's ends fall.
  std::vector<double> bursts;
  for (std::size_t i = 0; i < snaps.size(); ++i)
    if (i == 0 || snaps[i] - snaps[i - 1] > 2.0) bursts.push_back(snaps[i]);
  REQUIRE(bursts.size() >= 3);
  CHECK(bursts.size() >= 8);
  CHECK(bursts.size() <= 9);
  // ... locked to the forcing: the mean interval between bursts after the first (whose cycle began in
  // the ramp) is the period. The burst times scatter by +-0.1 s (measured), so the mean of 7 intervals by
  // at most 0.2 s / 7 = 0.7 %.
  const double interval = (bursts.back() - bursts[1]) / static_cast<double>(bursts.size() - 2);
  CHECK_THAT(interval, WithinRel(4.0, 0.01));
  CHECK(r.metrics.slack_time_fraction > 0.05);
  CHECK(r.metrics.min_tension == 0.0);
  CHECK(r.metrics.peak_snap_load > 2.0 * r.static_top_tension);
  CHECK(r.series.tension.minCoeff() >= 0.0);
  CHECK(*std::min_element(r.series.top_tension.begin(), r.series.top_tension.end()) >= 0.0);
}
