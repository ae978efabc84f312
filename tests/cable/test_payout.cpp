// SPDX-License-Identifier: MIT
// Winch payout with node insertion at the winch end (issue 3, validation 7).
#include <catch2/catch.hpp>
#include <cmath>
#include <memory>

#include "cable_test_support.hpp"
#include "seacable/cable/integrator.hpp"
#include "seacable/cable/payout.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/cable/statics.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// Issue 3, validation 7: suspended mass = m L(t) within 0.1 % (the node masses themselves are summed in
// the test below, to 1e-12) ...
// ... here the unstretched length the segments add up to against L(t): bookkeeping, exact but for
// rounding (measured 2.2e-16), so 1e-12.
constexpr double length_tolerance = 1e-12;
// ... and no tension spike above 1 % of the local mean: the specification (measured 0.87 %).
constexpr double spike_tolerance = 0.01;

/// A 5 t unit lowered from 50 m to 500 m of wire at 1 m/s (the winch speeding up and slowing down over 5 s)
/// from a still crane tip.
model::Model lowering(std::int64_t segments) {
  model::Model m;
  m.environment.water_depth = 1000.0;
  m.line_types.push_back(testing::wire(1.2, 0.008));
  m.line_types[0].ca_normal = 1.0;
  m.points.push_back({.name = "tip", .kind = model::PointKind::prescribed, .position = {0, 0, 10}});
  m.points.push_back({.name = "unit",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -40},
                      .mass = 5000.0,
                      .volume = 0.8,
                      .added_mass = {6000, 6000, 8000},
                      .drag_area = {4, 4, 6}});
  m.lines.push_back(
      {.name = "wire",
       .line_type = "wire",
       .end_a = "unit",
       .end_b = "tip",
       .length = 50.0,
       .segments = segments,
       .payout = model::Payout{.speed_history = {{0.0, 0.0}, {5.0, 1.0}, {450.0, 1.0}, {455.0, 0.0}},
                               .final_length = 500.0}});
  m.simulation = {.duration = 480.0, .integrator = model::Integrator::implicit, .output_interval = 0.1};
  return m;
}

}  // namespace

TEST_CASE("payout schedule: length is the integral of the speed, held at the final length",
          "[cable][payout]") {
  const cable::PayoutSchedule s(
      model::Payout{.speed_history = {{0.0, 0.0}, {5.0, 1.0}}, .start_time = 10.0, .final_length = 500.0},
      50.0);
  CHECK(s.length(5.0) == 50.0);
  CHECK_THAT(s.length(12.0), WithinAbs(50.0 + 0.5 * 0.2 * 2.0 * 2.0, 1e-12));  // 0.5 a t^2, a = 0.2 m/s^2
  CHECK_THAT(s.length(25.0), WithinAbs(50.0 + 2.5 + 10.0, 1e-12));
  CHECK(s.length(1000.0) == 500.0);
  CHECK(s.speed(1000.0) == 0.0);
  CHECK(s.speed(20.0) == 1.0);
}

TEST_CASE("paying out through node insertions: the lumped node masses sum to m L(t)", "[cable][payout]") {
  // The masses the integrator uses (Loads::mass) summed over the free nodes, not the recorded length:
  // a node inserted with a segment that carries no mass would keep L(t) and lose m l. Without added mass
  // (Ca = 0), each free node holds its body's mass and half of each adjacent segment's m l; the crane tip
  // (prescribed) holds the other half of the top segment. The segments below it keep the nominal 5 m, so
  // the top one is L(t) - (N - 1) 5 m with N segments, and the free nodes must hold m (L - l_top / 2)
  // besides the unit: exact but for rounding in a sum of some 20 terms (1e-15).
  model::Model m = lowering(10);
  m.line_types[0].ca_normal = 0.0;
  m.line_types[0].ca_tangential = 0.0;
  m.lines[0].payout = model::Payout{.speed_history = {{0.0, 0.0}, {2.0, 2.0}}, .final_length = 80.0};
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto schedule = std::make_shared<cable::PayoutSchedule>(*m.lines[0].payout, 50.0);
  system.add_winch(0, schedule);
  const auto statics = cable::solve_statics(system);
  cable::MotionState s{0.0, statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()),
                       Eigen::Matrix3Xd::Zero(3, system.free_count())};
  auto integrator = std::make_unique<cable::GeneralisedAlpha>(system, 0.8);
  cable::Loads loads = system.make_loads();
  const double unit = 5000.0 + 6000.0;  // the unit's mass and added mass in x
  const double l0 = 5.0, mass_per_length = 7.2;
  double worst = 0.0;
  int insertions = 0;
  for (int k = 0; k < 400; ++k) {  // 20 s: 50 m to 80 m at up to 2 m/s
    integrator->step(system, s, 0.05, loads);
    if (cable::regrid_winch_end(system.mutable_discretisation(), 0, l0, system.node_positions(),
                                system.node_velocities(), s)) {
      ++insertions;
      system.rebuild();
      loads = system.make_loads();
      integrator = std::make_unique<cable::GeneralisedAlpha>(system, 0.8);
    }
    system.evaluate(s.t, s.x, s.v, false, loads);
    double free_nodes = -unit;
    for (const auto& node_mass : loads.mass)
      free_nodes += node_mass(0, 0);
    const double length = schedule->length(s.t);
    const double top_segment = length - (system.free_count() - 1) * l0;
    worst = std::max(worst,
                     std::abs(free_nodes + 0.5 * mass_per_length * top_segment - mass_per_length * length) /
                         (mass_per_length * length));
  }
  INFO(insertions << " insertions, largest relative departure " << worst);
  CHECK(insertions == 6);  // 50 m of 10 segments to 80 m of 16
  CHECK(system.free_count() == 16);
  CHECK(worst < 1e-12);
}

TEST_CASE("paying out 50 m to 500 m: segments add up to L(t), no tension spike at insertions",
          "[cable][payout][slow]") {
  const waves::StillWater water;
  const auto coarse = cable::simulate(lowering(10), water);
  const auto fine = cable::simulate(lowering(20), water);  // nodes inserted twice as often, half as far apart
  REQUIRE(coarse.status == cable::RunStatus::ok);
  REQUIRE(fine.status == cable::RunStatus::ok);
  const cable::PayoutSchedule schedule(*lowering(10).lines[0].payout, 50.0);
  REQUIRE_THAT(schedule.length(460.0), WithinRel(500.0, 1e-12));
  const auto& s = coarse.series;
  double worst_length = 0.0, worst_spike = 0.0;
  for (std::size_t k = 0; k < s.time.size(); ++k) {
    // The sum of the segments' unstretched lengths (recorded as line_length).
    worst_length = std::max(worst_length, std::abs(s.line_length[k] / schedule.length(s.time[k]) - 1.0));
    if (k < 20 || k + 20 >= s.time.size()) continue;
    // Local mean over +-2 s; the coarse run against the fine one.
    double mean = 0.0;
    for (std::size_t j = k - 20; j <= k + 20; ++j)
      mean += fine.series.top_tension[j] / 41.0;
    worst_spike = std::max(worst_spike, std::abs(s.top_tension[k] - fine.series.top_tension[k]) / mean);
  }
  INFO("largest length error " << worst_length << ", largest departure from the finer run " << worst_spike
                               << ", top tension at the end " << s.top_tension.back() << " N");
  CHECK(worst_length < length_tolerance);
  CHECK(worst_spike < spike_tolerance);
  // The winch stopped at the final length; the unit hangs in equilibrium again (490 m of wet wire below
  // the surface, 10 m in air).
  CHECK_THAT(s.line_length.back(), WithinRel(500.0, 1e-12));
  const double wet = (7.2 - 1025.0 * 3.14159265358979 / 4 * 0.047 * 0.047) * 9.80665;
  double settled = 0.0;  // mean over the last 20 s
  for (std::size_t k = s.time.size() - 200; k < s.time.size(); ++k)
    settled += s.top_tension[k] / 200.0;
  CHECK_THAT(settled,
             WithinRel((5000.0 - 1025.0 * 0.8) * 9.80665 + wet * 490.0 + 7.2 * 9.80665 * 10.0, 0.01));
}
