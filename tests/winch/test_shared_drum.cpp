// SPDX-License-Identifier: MIT
// Several lines on one drum winch (issue 18, seed 004's arrangement): the drum turns under the sum of its
// lines' tensions and pays each out by its rotation.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/cable/simulation.hpp"
#include "winch_test_support.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

constexpr double shared_drum_rho = 1025.0;

/// A 5 t payload (0.5 m^3) hung 60 m below a fixed sheave on two identical wires (`pair`) that one drum
/// spools, or on one wire of twice their EA, mass and cross-section. No drag (a wire's drag goes with its
/// diameter, not its area): then the two are the same system, exactly.
model::Model shared_drum_lift(bool pair, const model::Winch& w) {
  model::Model m;
  m.environment.water_depth = 500.0;
  const double d = 0.047, scale = pair ? 1.0 : 2.0;
  m.line_types.push_back({.name = "wire",
                          .diameter = d * std::sqrt(scale),
                          .mass_per_length = 7.2 * scale,
                          .ea = 1.57e7 * scale,
                          .mbl = 1.5e6 * scale,
                          .axial_damping_ratio = 0.5,
                          .cd_normal = 0.0,
                          .cd_tangential = 0.0,
                          .ca_normal = 1.0});
  m.points.push_back({.name = "sheave", .kind = model::PointKind::fixed, .position = {0, 0, -5}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -65},
                      .mass = 5000.0,
                      .volume = 0.5,
                      .added_mass = {1000, 1000, 1000}});
  m.lines.push_back({.name = "wire_1",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "sheave",
                     .length = 60.0,
                     .segments = 12,
                     .winch = w});
  if (pair)
    m.lines.push_back({.name = "wire_2",
                       .line_type = "wire",
                       .end_a = "payload",
                       .end_b = "sheave",
                       .length = 60.0,
                       .segments = 12,
                       .drum = "wire_1"});
  m.simulation = {.duration = 4.0, .integrator = model::Integrator::implicit, .output_interval = 0.01};
  return m;
}

/// r 0.5 m, J 500 kg m^2, gear 50 at 90 %, 2000 N m motor: 90 kN at the drum, twice the load.
model::Winch shared_drum_winch() {
  return {.drum_radius = 0.5,
          .drum_inertia = 500.0,
          .gear_ratio = 50.0,
          .efficiency = 0.9,
          .max_torque = 2000.0,
          .max_speed = 2000.0};
}

}  // namespace

TEST_CASE("a drum holding two wires carries their sum: equal tensions, eta G tau = 2 T r", "[winch][body]") {
  // Held at zero speed (no brake: the speed loop holds it), the motor's torque balances the load:
  // eta G tau = r (T1 + T2), and T1 + T2 is the wet weight of payload and wires (vertical, at rest).
  const model::Winch w = shared_drum_winch();
  const auto m = shared_drum_lift(true, w);
  const auto r = testing::run_in_still_water(m);
  const double g = m.environment.gravity, area = std::numbers::pi / 4.0 * 0.047 * 0.047;
  const double wet = (5000.0 - shared_drum_rho * 0.5) * g + 2.0 * (7.2 - shared_drum_rho * area) * 60.0 * g;
  // By symmetry the wires' tensions are equal to round-off (measured: identical).
  CHECK_THAT(r.metrics.lines[1].max_tension, WithinRel(r.metrics.lines[0].max_tension, 1e-12));
  CHECK_THAT(r.metrics.lines[1].min_tension, WithinRel(r.metrics.lines[0].min_tension, 1e-12));
  CHECK(r.metrics.lines[2].max_tension == 0.0);  // no third line
  // At rest the end tensions add up to the wet weight within the statics' force tolerance, 1e-6 of it
  // (measured 2e-13); tolerance 1e-6.
  INFO("eta G tau " << w.efficiency * w.gear_ratio * r.metrics.winch_max_motor_torque << " N m, r W "
                    << w.drum_radius * wet << " N m; lines " << r.metrics.lines[0].max_tension << ", "
                    << r.metrics.lines[1].max_tension << " N");
  CHECK_THAT(w.efficiency * w.gear_ratio * r.metrics.winch_max_motor_torque,
             WithinRel(w.drum_radius * wet, 1e-6));
  CHECK(std::abs(r.metrics.winch_payout) < 1e-9);  // held (m)
}

TEST_CASE("two wires on one drum run as one wire of twice their EA and mass", "[winch][body]") {
  // Paying out at 1 m/s after 0.5 s: each wire is paid out by the drum's rotation, and the pair is the
  // single wire's system split in two (no drag), so the runs agree to round-off (measured 2e-14 over
  // 3600 explicit steps); tolerance 1e-10.
  model::Winch w = shared_drum_winch();
  w.speed = 1.0;
  w.start_time = 0.5;
  // Explicit: no Newton tolerance between the two runs, only round-off.
  auto pair_model = shared_drum_lift(true, w), single_model = shared_drum_lift(false, w);
  for (auto* m : {&pair_model, &single_model})
    m->simulation.integrator = model::Integrator::explicit_;
  const auto pair = testing::run_in_still_water(pair_model);
  const auto single = testing::run_in_still_water(single_model);
  REQUIRE(single.metrics.winch_payout > 2.0);  // the winch did pay out, and regridded the wire ends
  CHECK_THAT(pair.metrics.winch_payout, WithinRel(single.metrics.winch_payout, 1e-10));
  CHECK_THAT(pair.metrics.winch_max_motor_torque, WithinRel(single.metrics.winch_max_motor_torque, 1e-10));
  CHECK_THAT(pair.metrics.payload_max_displacement,
             WithinRel(single.metrics.payload_max_displacement, 1e-10));
  CHECK_THAT(2.0 * pair.metrics.lines[0].max_tension, WithinRel(single.metrics.lines[0].max_tension, 1e-10));
  CHECK_THAT(2.0 * pair.metrics.lines[1].min_tension, WithinRel(single.metrics.lines[0].min_tension, 1e-10));
  CHECK_THAT(2.0 * pair.metrics.top_tension_max, WithinRel(single.metrics.top_tension_max, 1e-10));
}
