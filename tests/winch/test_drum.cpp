// SPDX-License-Identifier: MIT
// Drum winch coupled to the cable model (issue 6, part 1): drum equation, limits, profiles, tension mode.
#include <Eigen/Cholesky>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/cable/simulation.hpp"
#include "seacable/model/check.hpp"
#include "seacable/waves/water_kinematics.hpp"
#include "seacable/winch/drum.hpp"
#include "winch_test_support.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

using seacable::testing::run_in_still_water;
namespace {

constexpr double rho = 1025.0;
constexpr double wire_diameter = 0.047;
const double wire_area = std::numbers::pi / 4.0 * wire_diameter * wire_diameter;

/// A 5 t payload (0.5 m^3, added mass 1 t in heave) on 100 m of wire below a crane tip at `tip_z`, and a
/// drum winch at the tip. With `neutral`, the wire weighs nothing in water (its mass is that of the water
/// it displaces), so that the suspended weight does not change as it is hauled in.
model::Model hanging_load(const model::Winch& w, bool neutral, double tip_z = -5.0) {
  model::Model m;
  m.environment.water_depth = 1000.0;
  m.line_types.push_back({.name = "wire",
                          .diameter = wire_diameter,
                          .mass_per_length = neutral ? rho * wire_area : 7.2,
                          .ea = 1.57e7,
                          .mbl = 1.5e6,
                          .axial_damping_ratio = 0.5,
                          .cd_normal = 0.0,
                          .cd_tangential = 0.0,
                          .ca_normal = 0.0});
  m.points.push_back({.name = "tip", .kind = model::PointKind::prescribed, .position = {0, 0, tip_z}});
  m.points.push_back({.name = "payload",
                      .kind = model::PointKind::free,
                      .position = {0, 0, tip_z - 100.0},
                      .mass = 5000.0,
                      .volume = 0.5,
                      .added_mass = {1000, 1000, 1000}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "payload",
                     .end_b = "tip",
                     .length = 100.0,
                     .segments = 20,
                     .winch = w});
  m.simulation = {.duration = 3.0, .integrator = model::Integrator::implicit, .output_interval = 0.01};
  return m;
}

/// The winch of the drum tests: r 0.5 m, J 500 kg m^2, gear 50 at 90 %, 800 N m motor.
model::Winch test_winch() {
  return {.drum_radius = 0.5,
          .drum_inertia = 500.0,
          .gear_ratio = 50.0,
          .efficiency = 0.9,
          .max_torque = 800.0,
          .max_speed = 2000.0};
}

/// Least-squares fit of y = c0 + c1 t + c2 t^2 over the samples with t in [t0, t1]; returns c2.
double quadratic_coefficient(const std::vector<double>& t, const std::vector<double>& y, double t0,
                             double t1) {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] < t0 || t[i] > t1) continue;
    const Eigen::Vector3d row(1.0, t[i], t[i] * t[i]);
    a += row * row.transpose();
    b += row * y[i];
  }
  return a.ldlt().solve(b)[2];
}

}  // namespace

TEST_CASE("drum at full torque hauls a hanging load in as the drum equation says", "[winch]") {
  // Haul-in asked at a speed the drive cannot reach in the test: the motor stays at its torque limit.
  model::Winch w = test_winch();
  w.speed = -20.0;
  w.acceleration = 1000.0;
  const model::Model m = hanging_load(w, true);
  const auto r = run_in_still_water(m);
  // Rigid-body reference (the line inextensible): (J / r^2 + M + Ma + m L) a = eta G tau_max / r - W, with
  // W the payload's wet weight (the wire is neutral in water). The line's axial mode rides on it and is
  // averaged out by a least-squares fit of L(t) over three of its periods.
  const double g = m.environment.gravity;
  const double weight = (5000.0 - rho * 0.5) * g;
  const double moving_mass = w.drum_inertia / (0.5 * 0.5) + 5000.0 + 1000.0 + rho * wire_area * 100.0;
  const double expected = (w.efficiency * w.gear_ratio * w.max_torque / 0.5 - weight) / moving_mass;
  const double fitted = -2.0 * quadratic_coefficient(r.series.time, r.series.line_length, 0.0, 3.0);
  // 1 %: the 15 m hauled in take 0.3 % of the moving mass with them (the reference keeps it), and the fit
  // leaves a fraction of the axial oscillation. Measured: 0.4 % low.
  constexpr double drum_equation_tolerance = 0.01;
  CHECK_THAT(fitted, WithinRel(expected, drum_equation_tolerance));
  CHECK_THAT(r.metrics.winch_max_motor_torque, WithinRel(w.max_torque, 1e-12));
}

TEST_CASE("drum speed and motor torque stay within their limits", "[winch]") {
  model::Winch w = test_winch();
  w.speed = -20.0;
  w.acceleration = 1000.0;
  w.max_speed = 600.0;  // 12 rad/s at the drum: 6 m/s of line
  w.max_power = 4.0e5;
  model::Model m = hanging_load(w, true);
  m.simulation.duration = 8.0;
  m.simulation.output_interval = 0.05;
  const auto r = run_in_still_water(m);
  CHECK(r.metrics.winch_max_motor_torque <= w.max_torque * (1.0 + 1e-12));
  CHECK(r.metrics.winch_max_power <= *w.max_power * (1.0 + 1e-9));
  // The speed loop holds the drum at the speed limit once reached (within the loop's one-step lag).
  CHECK(r.metrics.winch_max_drum_speed <= w.max_speed / w.gear_ratio * (1.0 + 1e-3));
  CHECK(r.metrics.winch_max_drum_speed >= 0.99 * w.max_speed / w.gear_ratio);
}

TEST_CASE("trapezoidal payout profile stops at the final length", "[winch]") {
  model::Winch w = test_winch();
  w.speed = 1.0;
  w.acceleration = 0.2;
  w.start_time = 1.0;
  w.final_length = 120.0;
  w.brake_torque = 1.0e5;
  model::Model m = hanging_load(w, false);
  m.simulation.duration = 30.0;
  m.simulation.output_interval = 0.1;
  const auto r = run_in_still_water(m);
  // 20 m at 1 m/s with 5 s ramps take 25 s from t = 1 s; the brake then holds the drum.
  constexpr double stop_tolerance = 0.01;  // m: the last step's travel at the creeping end of the profile
  CHECK_THAT(r.series.line_length.back(), WithinAbs(120.0, stop_tolerance));
  CHECK_THAT(r.metrics.winch_payout, WithinAbs(20.0, stop_tolerance));
  CHECK_THAT(r.metrics.winch_max_drum_speed, WithinRel(1.0 / 0.5, 0.01));
  // Midway the line runs at the profile speed.
  const auto at = [&](double t) {
    return r.series.line_length[static_cast<std::size_t>(std::lround(t / 0.1))];
  };
  CHECK_THAT((at(16.0) - at(12.0)) / 4.0, WithinRel(1.0, 0.01));
}

TEST_CASE("length control reaches and holds the target length", "[winch]") {
  model::Winch w = test_winch();
  w.control = model::WinchControl::length;
  w.target_length = 90.0;
  w.speed = 2.0;
  w.acceleration = 0.5;
  model::Model m = hanging_load(w, false);
  m.simulation.duration = 20.0;
  m.simulation.output_interval = 0.1;
  const auto r = run_in_still_water(m);
  CHECK_THAT(r.series.line_length.back(), WithinAbs(90.0, 0.01));
}

TEST_CASE("constant-tension winch keeps the tension within its deadband in regular heave", "[winch]") {
  // A crane tip heaving 1 m at 8 s over the hanging load: with a fixed length the top tension varies by
  // the payload's inertia (about 8 % of the weight); the tension winch pays out and hauls in to keep it
  // within 2 % of the set tension.
  model::Winch w = test_winch();
  w.control = model::WinchControl::tension;
  w.drum_inertia = 20.0;  // a light drum: the drum inertia's share of the tension deviation is small
  model::Model m = hanging_load(w, false, 10.0);
  // 25 m segments: the end segment's +-2 m travel stays clear of the winch-end regridding (split at 1.5,
  // merge at 0.5 nominal lengths), whose node merges on haul-in add tension blips of a few % on their own
  // (docs/cable-model.md, "Not yet"); 20 segments here give -5.5 % at the merges.
  m.lines[0].segments = 4;
  m.points[0].motion = model::RegularMotion{.amplitude = {0, 0, 1.0}, .period = 8.0};
  m.simulation.duration = 60.0;
  m.simulation.ramp = 8.0;
  m.simulation.output_interval = 0.05;

  model::Model fixed = m;
  fixed.lines[0].winch.reset();
  const auto reference = run_in_still_water(fixed);
  const double set = reference.static_top_tension;
  const double deadband = 0.02 * set;
  m.lines[0].winch->tension = set;
  m.lines[0].winch->tension_deadband = deadband;
  const auto r = run_in_still_water(m);
  INFO("fixed length: " << reference.metrics.top_tension_min << " .. " << reference.metrics.top_tension_max
                        << " N; winch: " << r.metrics.top_tension_min << " .. " << r.metrics.top_tension_max);
  CHECK(reference.metrics.top_tension_max - set > 2.0 * deadband);  // without the winch it leaves the band
  // 10 % over the band: the drum's inertia and the step's lag carry the tension past the band's edge.
  constexpr double deadband_overshoot = 1.1;
  CHECK(r.metrics.top_tension_max - set <= deadband_overshoot * deadband);
  CHECK(set - r.metrics.top_tension_min <= deadband_overshoot * deadband);
}

TEST_CASE("drum radius grows with the spooled wire", "[winch]") {
  model::Winch w = test_winch();
  w.drum_width = 1.0;
  w.spooled_length = 1000.0;
  const winch::Drum drum(w, 0.02, 100.0);
  // pi (r^2 - r0^2) w = S d^2: 1000 m of 20 mm wire on a 1 m wide drum of 0.5 m.
  CHECK_THAT(drum.radius(), WithinRel(std::sqrt(0.25 + 1000.0 * 0.0004 / std::numbers::pi), 1e-12));
}
