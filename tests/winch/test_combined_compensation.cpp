// SPDX-License-Identifier: MIT
// Passive plus active heave compensation on one line (issue 6, part 3): the compensator's stroke and the
// active winch's payout add in the line's length at end B.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/check.hpp"
#include "seacable/waves/water_kinematics.hpp"
#include "winch_test_support.hpp"

using namespace seacable;

using seacable::testing::run_in_still_water;
namespace {

/// 10 t payload (1 m^3, 2 t added mass, no drag) on 100 m of light wire (EA 1.57e7 N, 0.5 kg/m) from a
/// crane tip heaving 0.2 m at 2 rad/s (the passive compensator test's lift: gas spring k = 13.6 kN/m, a
/// natural frequency of 1.06 rad/s with the payload, so it isolates at 2 rad/s).
model::Model lift(bool passive, bool active) {
  model::Model m;
  m.environment.water_depth = 1000.0;
  m.line_types.push_back({.name = "wire",
                          .diameter = 0.01,
                          .mass_per_length = 0.5,
                          .ea = 1.57e7,
                          .mbl = 1.0e6,
                          .cd_normal = 0.0,
                          .cd_tangential = 0.0,
                          .ca_normal = 0.0});
  m.points.push_back({.name = "tip",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, 10.0},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 0.2}, .period = std::numbers::pi}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -90.0},
                      .mass = 10000.0,
                      .volume = 1.0,
                      .added_mass = {2000.0, 2000.0, 2000.0}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = 100.0,
                     .segments = 20});
  if (passive)
    m.compensator = model::Compensator{.line = "wire",
                                       .piston_area = 0.05,
                                       .accumulator_volume = 0.5,
                                       .precharge_pressure = 1.5e6,
                                       .polytropic_exponent = 1.3,
                                       .stroke = 3.0,
                                       .piston_mass = 200.0,
                                       .damping = 5000.0};
  if (active)
    // The crane tip's heave fed forward through a winch lag of 2 rad/s after 0.2 s of delay: the
    // residual tip motion the line sees is |1 - e^{-i w delay}| = 0.4 of it at 2 rad/s, so active control
    // alone is far from perfect and the compensator's spring has something left to isolate.
    m.lines[0].winch =
        model::Winch{.drum_radius = 1.0,
                     .drum_inertia = 5000.0,
                     .max_torque = 1.0e6,
                     .max_speed = 10.0,
                     .speed_loop_bandwidth = 20.0,
                     .control = model::WinchControl::active,
                     .controller = model::HeaveController{
                         .law = model::ControlLaw::pid, .feed_forward = 1.0, .bandwidth = 2.0, .delay = 0.2}};
  m.simulation = {.duration = 60.0,
                  .integrator = model::Integrator::implicit,
                  .ramp = 15.0,
                  .output_interval = 0.05,
                  .statistics_start = 30.0};
  return m;
}

}  // namespace

TEST_CASE("passive plus active compensation: less residual heave than either alone",
          "[winch][compensator][slow]") {
  const auto passive = run_in_still_water(lift(true, false));
  const auto active = run_in_still_water(lift(false, true));
  model::Model both_model = lift(true, true);
  both_model.simulation.heave_reference = true;
  const auto both = run_in_still_water(both_model);
  INFO("payload heave std: passive " << passive.metrics.payload_heave_std << " m, active "
                                     << active.metrics.payload_heave_std << " m, both "
                                     << both.metrics.payload_heave_std << " m; reduction factor "
                                     << both.metrics.heave_reduction_factor << "; stroke used "
                                     << passive.metrics.compensator_stroke_used << " m, then "
                                     << both.metrics.compensator_stroke_used << " m; winch speed rms "
                                     << active.metrics.winch_speed_rms << " m/s, then "
                                     << both.metrics.winch_speed_rms);
  // In series the two act as a product of transmissibilities (both below 1 at 2 rad/s): the combination
  // must beat the better of the two by a clear margin, not by rounding. 0.8: a margin well inside the
  // product estimate (about 0.4 of the better one), outside step and ramp effects of a few per cent.
  constexpr double margin = 0.8;
  CHECK(both.metrics.payload_heave_std < margin * passive.metrics.payload_heave_std);
  CHECK(both.metrics.payload_heave_std < margin * active.metrics.payload_heave_std);
  // Both parts act and are reported: stroke, end stops, winch speed, torque and power.
  CHECK(both.metrics.compensator_stroke_used > 0.0);
  CHECK(both.metrics.compensator_end_stop_hits == 0);
  CHECK(both.metrics.winch_max_drum_speed > 0.0);
  CHECK(both.metrics.winch_max_motor_torque > 0.0);
  CHECK(both.metrics.winch_max_power > 0.0);
  CHECK(both.metrics.winch_speed_rms > 0.0);
  CHECK(both.metrics.heave_reduction_factor > 1.0 / margin);
  // Quantitatively: the uncompensated payload (the reference run) follows the tip through the wire spring,
  // |H| = 1 / (1 - w^2 / wn^2), wn^2 = (EA/L) / (M + Ma + mL/3), a standard deviation of 0.2/sqrt(2) |H|;
  // 5 %: no damping in the model, so the start-up transient left over from the ramp stays in the record.
  const double wn2 = 1.57e7 / 100.0 / (12000.0 + 0.5 * 100.0 / 3.0);
  const double uncompensated = 0.2 / std::sqrt(2.0) / (1.0 - 4.0 / wn2);
  const double reference = both.metrics.heave_reduction_factor * both.metrics.payload_heave_std;
  CHECK_THAT(reference, Catch::Matchers::WithinRel(uncompensated, 0.05));
  // And in series the transmissibilities multiply (the winch follows the tip by feed-forward, whatever the
  // spring does): both = passive x active / uncompensated. 15 %: the product ignores the winch's residual
  // entering at the piston rather than at the tip (the piston's 200 kg against a 12 t payload) and the
  // transients above.
  CHECK_THAT(both.metrics.payload_heave_std,
             Catch::Matchers::WithinRel(
                 passive.metrics.payload_heave_std * active.metrics.payload_heave_std / reference, 0.15));
  // The spring in series takes the line's share of the winch's residual: the stroke used falls against
  // passive compensation alone, with the winch following the tip.
  CHECK(both.metrics.compensator_stroke_used < passive.metrics.compensator_stroke_used);
}

TEST_CASE("passive plus active compensation: the whole-model check", "[winch][compensator]") {
  CHECK(model::check(lift(true, true)).empty());
  model::Model m = lift(true, false);
  m.lines[0].payout = model::Payout{};
  const auto findings = model::check(m);
  REQUIRE(findings.size() == 1);
  CHECK(findings.front().key == "compensator.line");
}
