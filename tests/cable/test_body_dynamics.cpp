// SPDX-License-Identifier: MIT
// Rigid bodies on lines (issue 18): seed 004's platform's pendulum and bounce, a submerged body's pitch,
// a body on two cables at offsets, and action and reaction at the connections.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>
#include <vector>

#include "body_test_support.hpp"
#include "cable_test_support.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/cable/statics.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

struct Decay {
  std::vector<double> t, surge, heave, pitch;
  double energy_start = 0, energy_end = 0, energy_spread = 0;  ///< J: CableSystem::energy, bodies included
};

/// Free decay from statics after the body's velocity (body axes) is kicked and its pitch tilted; implicit:
/// generalised-alpha at rho_inf = 0.8 (the scheme's default), else symplectic Euler.
Decay free_decay(const model::Model& m, const cable::Vector6& kick, double pitch, double duration, double dt,
                 bool implicit = false) {
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto statics = cable::solve_statics(system);
  cable::MotionState s{0.0, statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()),
                       Eigen::Matrix3Xd::Zero(3, system.free_count()), statics.bodies};
  auto& body = s.bodies[0];
  const Eigen::Vector3d x0 = body.position;
  body.velocity = kick;
  body.orientation =
      body.orientation * Eigen::Quaterniond(Eigen::AngleAxisd(pitch, Eigen::Vector3d::UnitY()));
  cable::SymplecticEuler explicit_scheme;
  cable::GeneralisedAlpha implicit_scheme(system);
  cable::Integrator& integrator =
      implicit ? static_cast<cable::Integrator&>(implicit_scheme) : explicit_scheme;
  cable::Loads loads = system.make_loads();
  Decay d;
  system.set_bodies(s.bodies);
  d.energy_start = system.energy(s.x, s.v);
  double low = d.energy_start, high = d.energy_start;
  const auto steps = static_cast<int>(std::lround(duration / dt));
  for (int k = 0; k < steps; ++k) {
    integrator.step(system, s, dt, loads);
    d.t.push_back(s.t);
    d.surge.push_back(body.position.x() - x0.x());
    d.heave.push_back(body.position.z() - x0.z());
    d.pitch.push_back(cable::angles_from_orientation(body.orientation).y());
    if (k % (implicit ? 10 : 100) == 9) {
      system.set_bodies(s.bodies);
      const double e = system.energy(s.x, s.v);
      low = std::min(low, e), high = std::max(high, e);
    }
  }
  system.set_bodies(s.bodies);
  d.energy_end = system.energy(s.x, s.v);
  d.energy_spread = high - low;
  return d;
}

double hertz(const std::vector<double>& t, const std::vector<double>& y) {
  return testing::crossing_frequency(t, y) / (2.0 * std::numbers::pi);
}

}  // namespace

TEST_CASE("seed 004's platform swings at sqrt(g/L)/2pi and bounces at sqrt(4 EA/(L m))/2pi",
          "[cable][body]") {
  // Cao et al. 2017 (seed 004) report the x/y natural frequency 0.186 Hz; for parallel equal cables it is
  // the pendulum sqrt(g/L)/2pi = 0.18585 Hz at L = 7.19 m, and the bounce is sqrt(4 EA/(L m))/2pi =
  // 5.322 Hz (digest sec. 3, [DER]). Issue 18 asks for both within 0.5 % from free decay.
  const auto m = testing::seed004_platform();
  const double g = 9.81, length = 7.19, ea = 1.2e11 * 2.01e-4, mass = 1.2e4;
  const double pendulum = std::sqrt(g / length) / (2.0 * std::numbers::pi);
  const double bounce = std::sqrt(4.0 * ea / (length * mass)) / (2.0 * std::numbers::pi);
  cable::Vector6 surge = cable::Vector6::Zero(), heave = cable::Vector6::Zero();
  surge[0] = 0.02;
  heave[2] = 0.01;
  const auto swing = free_decay(m, surge, 0.0, 16.5, 2e-4);
  const auto bob = free_decay(m, heave, 0.0, 2.0, 2e-4);
  // Measured 0.185852 Hz (-0.028 %, the cables' stretch and mass) and 5.32076 Hz (-0.025 %); tolerances
  // 0.1 %. Against the paper's 0.186 Hz, given to 3 digits (+-0.27 %), the 0.5 % (measured -0.08 %).
  CHECK_THAT(hertz(swing.t, swing.surge), WithinRel(pendulum, 1e-3));
  CHECK_THAT(hertz(swing.t, swing.surge), WithinRel(0.186, 5e-3));
  CHECK_THAT(hertz(bob.t, bob.heave), WithinRel(bounce, 1e-3));
  // Without damping the energy of lines and body (CableSystem::energy) stays put: the coupling neither
  // makes nor loses work. Measured over 16.5 s: spread 9.2e-4 J, end minus start 8.9e-5 J, against the
  // kick's 1/2 m v^2 = 2.4 J; tolerances twice those.
  const double kick = 0.5 * mass * 0.02 * 0.02;
  CHECK(swing.energy_spread < 8e-4 * kick);
  CHECK(std::abs(swing.energy_end - swing.energy_start) < 8e-5 * kick);
}

TEST_CASE("a submerged body pitches at 2 pi sqrt((I + Ia) / (B GB))", "[cable][body]") {
  // A body hung at its CoG (no moment from the line) with its centre of buoyancy GB = 0.3 m above it:
  // the restoring moment is B GB sin(theta), B = rho g V. Issue 18: within 1 %.
  model::Model m;
  m.environment.water_depth = 100.0;
  m.line_types.push_back(testing::wire());
  m.points.push_back({.name = "hook", .kind = model::PointKind::fixed, .position = {0, 0, -10}});
  model::Body unit{.name = "unit",
                   .kind = model::BodyKind::free,
                   .position = {0, 0, -20.05},
                   .mass = 2000.0,
                   .inertia = {500.0, 500.0, 500.0},
                   .volume = 1.0,
                   .centre_of_buoyancy = Eigen::Vector3d(0, 0, 0.3),
                   .added_mass = {1000, 1000, 1000, 200, 200, 200}};
  unit.connections.push_back({.name = "lift", .position = {0, 0, 0}});
  m.bodies.push_back(unit);
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "unit.lift",
                     .end_b = "hook",
                     .length = 10.0,
                     .segments = 5});
  const double b = m.environment.water_density * m.environment.gravity * 1.0;
  const double period = 2.0 * std::numbers::pi * std::sqrt((500.0 + 200.0) / (b * 0.3));
  const auto d = free_decay(m, cable::Vector6::Zero(), 3.0 * std::numbers::pi / 180.0, 4.2 * period, 5e-4);
  // Measured 3.02775 s against 3.02723 s (+0.017 %: the 3 degree amplitude, + 0.017 % by theta^2 / 16);
  // tolerance 0.1 %.
  CHECK_THAT(1.0 / hertz(d.t, d.pitch), WithinRel(period, 1e-3));
  // The implicit scheme at 10 ms, 300 steps a period: generalised-alpha's period error (omega dt)^2 / 12 is
  // 4e-5. Measured 3.02787 s (+0.021 %: the amplitude's 0.017 % and the scheme's); tolerance 0.1 %,
  // within issue 18's 1 %.
  const auto implicit =
      free_decay(m, cable::Vector6::Zero(), 3.0 * std::numbers::pi / 180.0, 4.2 * period, 0.01, true);
  CHECK_THAT(1.0 / hertz(implicit.t, implicit.pitch), WithinRel(period, 1e-3));
}

TEST_CASE("a body on two cables at offsets: static tensions and tilt against the closed form",
          "[cable][body]") {
  // A 1000 kg body, its CoG at a = 1 m from cable 1 and b = 2 m from cable 2, hung on two vertical cables
  // of 5 m from fixed points: moments about the CoG give T1 = W b / (a + b), T2 = W a / (a + b) at the
  // connections; each cable stretches by (T + w L / 2) L / EA, and the body pitches by
  // sin(theta) = (stretch_2 - stretch_1) / (a + b) (body x axis from cable 1 to cable 2).
  model::Model m;
  m.environment.water_depth = 100.0;
  const double ea = 1.0e6, w_line = 1.0, length = 5.0, a = 1.0, bb = 2.0, mass = 1000.0;
  const double g = m.environment.gravity;
  m.line_types.push_back({.name = "rope", .diameter = 0.02, .mass_per_length = w_line, .ea = ea, .mbl = 1e6});
  m.points.push_back({.name = "top_1", .kind = model::PointKind::fixed, .position = {-a, 0, 20}});
  m.points.push_back({.name = "top_2", .kind = model::PointKind::fixed, .position = {bb, 0, 20}});
  model::Body body{.name = "beam",
                   .kind = model::BodyKind::free,
                   .position = {0, 0, 15.0},
                   .mass = mass,
                   .inertia = {100.0, 400.0, 400.0}};
  body.connections = {{.name = "end_1", .position = {-a, 0, 0}}, {.name = "end_2", .position = {bb, 0, 0}}};
  m.bodies.push_back(body);
  m.lines.push_back({.name = "c1",
                     .line_type = "rope",
                     .end_a = "beam.end_1",
                     .end_b = "top_1",
                     .length = length,
                     .segments = 10});
  m.lines.push_back({.name = "c2",
                     .line_type = "rope",
                     .end_a = "beam.end_2",
                     .end_b = "top_2",
                     .length = length,
                     .segments = 10});
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto statics = cable::solve_statics(system);
  cable::Loads loads = system.make_loads();
  system.evaluate(0.0, statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()), false, loads);
  const double weight = mass * g;
  const double t1 = system.end_tension(0, false, loads.tension),
               t2 = system.end_tension(1, false, loads.tension);
  // The statics' force tolerance, 1e-6 of the weight, is 3e-6 of T2; measured 4e-9 and 5e-8.
  CHECK_THAT(t1, WithinRel(weight * bb / (a + bb), 1e-5));
  CHECK_THAT(t2, WithinRel(weight * a / (a + bb), 1e-5));
  const double s1 = (t1 + 0.5 * w_line * length * g) * length / ea,
               s2 = (t2 + 0.5 * w_line * length * g) * length / ea;
  const double pitch = cable::angles_from_orientation(statics.bodies[0].orientation).y();
  // The closed form leaves out the cables' lean, (a + b)(1 - cos theta) / L = 1e-5 rad, and the tension's
  // change along a segment; measured within 1e-6; tolerance 1e-4.
  CHECK_THAT(std::sin(pitch), WithinRel((s2 - s1) / (a + bb), 1e-4));
}

TEST_CASE("at every connection the body's force is the line's end force", "[cable][body]") {
  // Action and reaction: the force the body takes at a connection is the end load a load cell on the
  // line would measure (CableSystem::end_tension, computed apart), and the body's balance in statics is
  // that of the four connection forces against the weight.
  const auto m = testing::seed004_platform(6, 1.3);
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto statics = cable::solve_statics(system);
  cable::Loads loads = system.make_loads();
  // A displaced, turning state, so that the four cables pull differently.
  cable::MotionState s{0.0, statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()),
                       Eigen::Matrix3Xd::Zero(3, system.free_count()), statics.bodies};
  s.bodies[0].position += Eigen::Vector3d(0.05, -0.02, 0.003);
  s.bodies[0].orientation = s.bodies[0].orientation * Eigen::Quaterniond(Eigen::AngleAxisd(
                                                          0.01, Eigen::Vector3d(1, 2, 3).normalized()));
  s.bodies[0].velocity << 0.1, 0.0, 0.02, 0.01, 0.0, 0.03;
  system.set_bodies(s.bodies);
  system.evaluate(0.0, s.x, s.v, false, loads);
  const auto& d = system.discretisation();
  Eigen::Vector3d total = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  for (int line = 0; line < 4; ++line) {
    const int node =
        d.segments[static_cast<std::size_t>(d.line_segments[static_cast<std::size_t>(line)].front())].a;
    const Eigen::Vector3d f = loads.connection_force.col(node);
    CHECK_THAT(f.norm(), WithinRel(system.end_tension(line, false, loads.tension), 1e-14));
    total += f;
    moment += (system.node_positions().col(node) - s.bodies[0].position).cross(f);
  }
  // The body's load is the weight plus these, in body axes.
  const Eigen::Matrix3d r = s.bodies[0].rotation();
  const Eigen::Vector3d weight(0, 0, -1.2e4 * 9.81);
  CHECK(((r * loads.body_load[0].head<3>()) - (total + weight)).norm() < 1e-12 * weight.norm());
  CHECK(((r * loads.body_load[0].tail<3>()) - moment).norm() < 1e-12 * weight.norm());
  // In statics the connections carry the weight.
  system.set_bodies(statics.bodies);
  system.evaluate(0.0, statics.x, Eigen::Matrix3Xd::Zero(3, system.free_count()), false, loads);
  CHECK(loads.body_load[0].cwiseAbs().maxCoeff() < 1e-6 * weight.norm());  // the statics tolerance
}

TEST_CASE("the implicit scheme couples the body: the same frequencies at steps 50-200 times longer",
          "[cable][body]") {
  // The body's 6 x 6 block bordered onto its lines' node blocks (Schur complement), the same references
  // as the explicit tests above; generalised-alpha's period error at these steps is (omega dt)^2 / 12 <
  // 1e-4.
  const auto m = testing::seed004_platform();
  const double pendulum = std::sqrt(9.81 / 7.19) / (2.0 * std::numbers::pi);
  const double bounce = std::sqrt(4.0 * 1.2e11 * 2.01e-4 / (7.19 * 1.2e4)) / (2.0 * std::numbers::pi);
  cable::Vector6 surge = cable::Vector6::Zero(), heave = cable::Vector6::Zero();
  surge[0] = 0.02;
  heave[2] = 0.01;
  const auto swing = free_decay(m, surge, 0.0, 16.5, 0.01, true);
  const auto bob = free_decay(m, heave, 0.0, 2.0, 0.001, true);
  // Measured 0.185850 Hz (-0.030 %) and 5.32022 Hz (-0.035 %); tolerances 0.1 %.
  CHECK_THAT(hertz(swing.t, swing.surge), WithinRel(pendulum, 1e-3));
  CHECK_THAT(hertz(bob.t, bob.heave), WithinRel(bounce, 1e-3));
  // Still water, no damping: rho_inf = 0.8 damps only what the step does not resolve. Measured 7.8e-4 J
  // lost over 16.5 s of the kick's 2.4 J; tolerance twice that.
  CHECK(std::abs(swing.energy_end - swing.energy_start) < 1.6e-3);
}

TEST_CASE("the run records each body's pose, as its motion metrics see it", "[cable][body]") {
  // Seed 004's platform, its four sheaves swaying 0.05 m in x at 5 s (ramped in over 2 s), 6 s implicit:
  // the recorded surge (every 10 ms) is a sampling of what the metrics take at every 5 ms step, so its
  // largest excursion after the ramp is below body_surge_max and, the swing being sampled 500 times a
  // period, within 1e-3 of it (measured: equal, the peak fell on a sample).
  auto m = testing::seed004_platform();
  for (auto& p : m.points) {
    p.kind = model::PointKind::prescribed;
    p.motion = model::RegularMotion{.amplitude = {0.05, 0, 0}, .period = 5.0};
  }
  m.simulation = {.duration = 6.0,
                  .time_step = 0.005,
                  .integrator = model::Integrator::implicit,
                  .ramp = 2.0,
                  .output_interval = 0.01};
  const waves::StillWater water;
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  const auto& pose = r.series.body_pose;
  REQUIRE(pose.cols() == 6);
  REQUIRE(pose.rows() == static_cast<Eigen::Index>(r.series.time.size()));
  // Sample 0 is the static pose: the platform level, its CoG at the centre.
  CHECK_THAT(pose(0, 0), WithinAbs(0.0, 1e-9));
  CHECK_THAT(pose(0, 4), WithinAbs(0.0, 1e-9));
  double surge = 0.0;
  for (Eigen::Index k = 0; k < pose.rows(); ++k)
    if (r.series.time[static_cast<std::size_t>(k)] >= 2.0)
      surge = std::max(surge, std::abs(pose(k, 0) - pose(0, 0)));
  REQUIRE(r.metrics.body_surge_max > 0.01);
  CHECK(surge <= r.metrics.body_surge_max);
  CHECK_THAT(surge, WithinRel(r.metrics.body_surge_max, 1e-3));
}
