// SPDX-License-Identifier: MIT
// Seabed friction while a winch hauls a grounded chain in: the pull is the Coulomb friction mu w L of the
// chain still on the bed (plus its small drag), and the line shortens by the winch's speed.
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

TEST_CASE("hauling a grounded chain in: winch tension = axial friction mu w L", "[cable][seabed][payout]") {
  // 100 m of chain (94.5 kg/m, d 0.141 m) lying straight on a 50 m seabed, hauled at 0.2 m/s by a winch at
  // seabed level 101 m away; axial friction 0.5, lateral 1.0; a light free end (no anchor).
  model::Model m;
  m.environment.water_depth = 50.0;
  m.environment.seabed = {.stiffness = 1e6,
                          .damping_ratio = 0.5,
                          .friction_axial = 0.5,
                          .friction_lateral = 1.0,
                          .friction_velocity = 0.01};
  m.line_types.push_back({.name = "chain",
                          .diameter = 0.141,
                          .mass_per_length = 94.5,
                          .ea = 1e9,
                          .mbl = 1e7,
                          .cd_normal = 1.2,
                          .cd_tangential = 0.05});
  m.points.push_back({.name = "end", .kind = model::PointKind::free, .position = {0, 0, -50}, .mass = 1.0});
  m.points.push_back({.name = "winch", .kind = model::PointKind::fixed, .position = {101, 0, -50}});
  m.lines.push_back(
      {.name = "chain",
       .line_type = "chain",
       .end_a = "end",
       .end_b = "winch",
       .length = 100.0,
       .segments = 50,
       .payout = model::Payout{.speed_history = {{0.0, 0.0}, {5.0, -0.2}}, .final_length = 60.0}});
  m.simulation = {.duration = 150.0, .integrator = model::Integrator::implicit, .output_interval = 0.5};
  const waves::StillWater water;
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  const double w = (94.5 - 1025.0 * std::numbers::pi / 4 * 0.141 * 0.141) * m.environment.gravity;
  // At t = 100 s the winch has hauled in 0.2 (100 - 2.5) = 19.5 m: 80.5 m of chain slide on the bed.
  const auto k = static_cast<std::size_t>(100.0 / 0.5);
  REQUIRE(r.series.time[k] == 100.0);
  CHECK_THAT(r.series.line_length[k], WithinRel(80.5, 1e-9));
  // The pull balances the axial Coulomb friction of the sliding length: the line but the half end segment
  // whose weight rests on the winch node. Tangential drag at 0.2 m/s adds 0.5 rho Cd_t pi d v^2 = 0.45 N/m
  // against 0.5 w = 353 N/m, 0.13 %: within 0.5 %.
  Eigen::Index segments = 0;
  for (Eigen::Index c = 0; c < r.series.tension.cols(); ++c)
    segments += std::isnan(r.series.tension(k, c)) ? 0 : 1;
  const double end_segment = r.series.line_length[k] - 2.0 * static_cast<double>(segments - 1);
  CHECK_THAT(r.series.top_tension[k], WithinRel(0.5 * w * (80.5 - 0.5 * end_segment), 5e-3));
  // The free end slides with the winch: statics pulled the line straight (end at x = 1 m), then 19.5 m.
  CHECK_THAT(r.series.payload_position(static_cast<Eigen::Index>(k), 0), WithinRel(20.5, 1e-3));
  CHECK_THAT(r.series.line_length.back(), WithinRel(100.0 - 0.2 * 147.5, 1e-9));
}
