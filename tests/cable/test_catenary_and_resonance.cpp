// SPDX-License-Identifier: MIT
// A grounded mooring line against the closed-form elastic catenary, and the first axial resonance of a
// payload on a long cable against beta tan(beta) = m L / (M + Ma) (issue 3, validations 2 and 3).
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "cable_test_support.hpp"
#include "reference/axial_modes.hpp"
#include "reference/catenary.hpp"
#include "seacable/cable/statics.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// Issue 3 asked for 0.5 % (validation 2, 50 segments) and 2 % (validation 3): the specification. What the
// tests measure is far less, and the tolerances below sit at that plus a stated margin.
constexpr double catenary_specification = 5e-3, resonance_specification = 0.02;
// The 50-segment chain's own error against the continuous catenary, deterministic (statics, no time step):
// measured -4.3e-4 (top tension), -7.3e-4 (horizontal tension), +3.9e-4 (touchdown); 1.5 times each.
constexpr double top_tension_tolerance = 6.5e-4, horizontal_tolerance = 1.1e-3, touchdown_tolerance = 6e-4;
// The trapezoidal rule (rho_inf = 1) at 200 steps per period lengthens the period by (w dt)^2 / 12 =
// 8e-5; the 50-segment chain and the higher modes in the released shape add as much again. Measured:
// -1.1e-4 (500 m) and +1.0e-4 (2000 m); 3 times that.
constexpr double resonance_tolerance = 3e-4;
static_assert(horizontal_tolerance < catenary_specification && resonance_tolerance < resonance_specification);

}  // namespace

TEST_CASE("grounded chain: top and horizontal tension and touchdown match the elastic catenary",
          "[cable][statics]") {
  // The chain of Mavrakos & Chatjigeorgiou (1997) Table 1 (94.5 kg/m, d 0.141 m, EA 1e9 N, w 770 N/m), 300 m
  // from an anchor on a flat 100 m seabed to a fairlead 95 m above it and 260 m away.
  model::Model m;
  m.environment.water_depth = 100.0;
  m.environment.gravity = 9.81;
  m.environment.seabed.stiffness = 1e7;  // stiff, so that the penetration (w / k ~ 0.1 mm) is negligible
  m.line_types.push_back(
      {.name = "chain", .diameter = 0.141, .mass_per_length = 94.5, .ea = 1e9, .mbl = 1e7});
  m.points.push_back({.name = "anchor", .kind = model::PointKind::fixed, .position = {0, 0, -100}});
  m.points.push_back({.name = "fairlead", .kind = model::PointKind::fixed, .position = {260, 0, -5}});
  m.lines.push_back({.name = "chain",
                     .line_type = "chain",
                     .end_a = "anchor",
                     .end_b = "fairlead",
                     .length = 300.0,
                     .segments = 50});
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto statics = cable::solve_statics(system);

  const double w = (94.5 - 1025.0 * std::numbers::pi / 4 * 0.141 * 0.141) * 9.81;
  const auto exact = reference::solve_catenary({.length = 300.0, .weight = w, .ea = 1e9}, 260.0, 95.0);
  REQUIRE(exact.seabed_length > 50.0);  // the case is grounded, as intended

  const auto& x = system.node_positions();
  const int top_segment = static_cast<int>(statics.tension.size()) - 1;
  const Eigen::Vector3d top_dir = (x.col(x.cols() - 1) - x.col(x.cols() - 2)).normalized();
  const double horizontal = statics.tension[top_segment] * top_dir.x();
  // Grounded length from the seabed reactions: on a frictionless bed each grounded metre rests its weight
  // on the bed, so the reactions sum to w L_B, less the half segment at the anchor whose weight the fixed
  // anchor node takes; this resolves the touchdown within a segment.
  double reaction = 0.0;
  const double l0 = 300.0 / 50.0;
  for (Eigen::Index i = 1; i + 1 < x.cols(); ++i)
    reaction += 1e7 * l0 * std::max(0.0, -100.0 - x(2, i));
  const double touchdown = (reaction / w + 0.5 * l0) * (1.0 + horizontal / 1e9);
  INFO("statics in " << statics.iterations << " iterations");
  CHECK_THAT(system.end_tension(0, true, statics.tension),
             WithinRel(exact.top_tension, top_tension_tolerance));
  CHECK_THAT(horizontal, WithinRel(exact.horizontal_tension, horizontal_tolerance));
  CHECK_THAT(touchdown, WithinRel(exact.touchdown_x, touchdown_tolerance));
}

TEST_CASE("first axial resonance of a payload on a long cable", "[cable][dynamics]") {
  const double length = GENERATE(500.0, 2000.0);
  const double payload_mass = 5000.0, heave_added_mass = 8000.0;
  auto lift = [&](double mass) {
    model::Model m;
    m.environment.water_depth = 3000.0;
    m.line_types.push_back(testing::wire());
    m.points.push_back({.name = "tip", .kind = model::PointKind::fixed, .position = {0, 0, -1}});
    m.points.push_back({.name = "unit",
                        .kind = model::PointKind::free,
                        .position = {0, 0, -1 - length},
                        .mass = mass,
                        .volume = 0.8,
                        .added_mass = {0, 0, heave_added_mass}});
    m.lines.push_back({.name = "wire",
                       .line_type = "wire",
                       .end_a = "unit",
                       .end_b = "tip",
                       .length = length,
                       .segments = 50});
    return m;
  };
  const waves::StillWater water;
  // Released from the equilibrium of a 10 % heavier unit: the initial shape is the static one of a load at
  // the unit, which is close to the first mode's, so the free vibration is mostly that mode.
  cable::CableSystem heavier(cable::discretise(lift(1.1 * payload_mass)),
                             lift(1.1 * payload_mass).environment, water);
  const auto start = cable::solve_statics(heavier);
  const model::Model nominal = lift(payload_mass);
  cable::CableSystem system(cable::discretise(nominal), nominal.environment, water);
  const double rest = cable::solve_statics(system).x(2, 0);

  const double exact =
      reference::axial_frequencies(length, 7.2, 1.57e7, payload_mass + heave_added_mass, 1)[0];  // rad/s
  cable::GeneralisedAlpha integrator(system, 1.0);
  cable::MotionState s{0.0, start.x, Eigen::Matrix3Xd::Zero(3, system.free_count()),
                       Eigen::Matrix3Xd::Zero(3, system.free_count())};
  cable::Loads loads = system.make_loads();
  const double dt = 2.0 * std::numbers::pi / exact / 200.0;
  std::vector<double> t, z;
  for (int k = 0; k < 200 * 20; ++k) {
    integrator.step(system, s, dt, loads);
    t.push_back(s.t);
    z.push_back(s.x(2, 0) - rest);
  }
  INFO("length " << length << " m: beta tan beta gives " << exact << " rad/s");
  CHECK_THAT(testing::crossing_frequency(t, z), WithinRel(exact, resonance_tolerance));
}
