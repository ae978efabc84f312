// SPDX-License-Identifier: MIT
// The anchor force and seabed clearance metrics of a run against the elastic catenary: a chain span
// hanging between two fixed points in mid-water, at rest, so the run's metrics are those of its statics.
#include <catch2/catch.hpp>
#include <numbers>

#include "reference/catenary.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// The chain of Mavrakos & Chatjigeorgiou (1997) Table 1 (94.5 kg/m, d 0.141 m, EA 1e9 N): 1000 m of it
// between two points 900 m apart, both 250 m above a flat seabed in 375 m of water: it sags about 185 m,
// its middle well clear of the seabed.
constexpr double span = 900.0, length = 1000.0, height = 250.0, depth = 375.0;
constexpr std::int64_t segments = 50;

model::Model hanging_span() {
  model::Model m;
  m.environment.water_depth = depth;
  m.line_types.push_back(
      {.name = "chain", .diameter = 0.141, .mass_per_length = 94.5, .ea = 1e9, .mbl = 1e7});
  m.points.push_back({.name = "a", .kind = model::PointKind::fixed, .position = {0, 0, height - depth}});
  m.points.push_back({.name = "b", .kind = model::PointKind::fixed, .position = {span, 0, height - depth}});
  m.lines.push_back({.name = "span",
                     .line_type = "chain",
                     .end_a = "a",
                     .end_b = "b",
                     .length = length,
                     .segments = segments});
  m.simulation.duration = 1.0;
  return m;
}

}  // namespace

TEST_CASE("cable: a hanging span's anchor force and seabed clearance match the elastic catenary",
          "[cable][statics]") {
  const auto m = hanging_span();
  const waves::StillWater water;
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);

  const double w =
      (94.5 - m.environment.water_density * std::numbers::pi / 4 * 0.141 * 0.141) * m.environment.gravity;
  const reference::CatenaryLine line{.length = length, .weight = w, .ea = 1e9, .seabed = false};
  const auto exact = reference::solve_catenary(line, span, 0.0);
  // The lowest point of the symmetric span is its middle (a node of the even segmentation): its height
  // above the seabed is the clearance.
  const double clearance = height + reference::catenary_point(line, exact, 0.5 * length).z;
  REQUIRE(clearance > 10.0);  // suspended, as intended
  const auto& metrics = r.metrics;
  INFO("clearance " << metrics.seabed_clearance_min << " m (catenary " << clearance << " m); anchor H "
                    << metrics.anchor_horizontal_force_mean << " N (" << exact.horizontal_tension << "), V "
                    << metrics.anchor_vertical_force_mean << " N (" << exact.anchor_vertical << ")");
  // The 50-segment chain's own error (statics, no time step; the run stays at rest). Measured: clearance
  // -6.4e-4 (58.760 m against 58.798 m: the sag, 191 m, is 2e-4 deeper), H -1.4e-4, V 4e-10 (- w L / 2 by
  // symmetry, the half segment on the anchor node counted). Each about twice that.
  constexpr double clearance_tolerance = 1.2e-3, horizontal_tolerance = 3e-4, vertical_tolerance = 1e-8;
  CHECK_THAT(metrics.seabed_clearance_min, WithinRel(clearance, clearance_tolerance));
  CHECK_THAT(metrics.anchor_horizontal_force_mean, WithinRel(exact.horizontal_tension, horizontal_tolerance));
  CHECK_THAT(metrics.anchor_horizontal_force_max, WithinRel(exact.horizontal_tension, horizontal_tolerance));
  CHECK_THAT(metrics.anchor_vertical_force_mean, WithinRel(exact.anchor_vertical, vertical_tolerance));
  CHECK_THAT(metrics.anchor_vertical_force_min, WithinRel(exact.anchor_vertical, vertical_tolerance));
  CHECK_THAT(metrics.anchor_vertical_force_max, WithinRel(exact.anchor_vertical, vertical_tolerance));
}

TEST_CASE("cable: the seabed clearance of a line resting on the seabed is its penetration",
          "[cable][statics]") {
  // The same span with its ends 50 m above the seabed: its middle rests there, pressed in by its weight
  // per metre over the seabed's stiffness per metre (w / k = 7.7 mm at the default 1e5 N/m/m).
  auto m = hanging_span();
  for (auto& p : m.points)
    p.position.z() = 50.0 - depth;
  const waves::StillWater water;
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  const double w =
      (94.5 - m.environment.water_density * std::numbers::pi / 4 * 0.141 * 0.141) * m.environment.gravity;
  // A grounded node carries its neighbours' half segments on its spring: penetration w / k exactly where
  // the line lies flat. Measured: equal to 1e-10 m; 1e-4 m (1 % of it) is the margin.
  CHECK_THAT(r.metrics.seabed_clearance_min, WithinAbs(-w / m.environment.seabed.stiffness, 1e-4));
  // On the seabed the line leaves the anchor downwards: its vertical force at the anchor is negative.
  CHECK(r.metrics.anchor_vertical_force_mean < 0.0);
}

TEST_CASE("cable: on a sloped seabed the clearance is measured along its normal", "[cable][statics]") {
  // The resting span again, on a seabed inclined 0.1 rad along +x: ends 50 m above it, the middle on it.
  // Where it lies straight along the slope the bed carries the normal part of its weight, w cos(alpha),
  // on its spring: penetration w cos(alpha) / k along the normal.
  auto m = hanging_span();
  m.environment.seabed.slope = 0.1;
  for (auto& p : m.points)
    p.position.z() = m.environment.seabed_z(p.position.x(), p.position.y()) + 50.0;
  const waves::StillWater water;
  const auto r = cable::simulate(m, water);
  REQUIRE(r.status == cable::RunStatus::ok);
  const double w =
      (94.5 - m.environment.water_density * std::numbers::pi / 4 * 0.141 * 0.141) * m.environment.gravity;
  const double penetration = w * std::cos(0.1) / m.environment.seabed.stiffness;  // 7.66 mm
  // Measured: equal to 1e-10 m. 1e-5 m (0.1 %) is the margin, and tells the normal from the vertical
  // (0.5 % deeper, 3.8e-5 m).
  CHECK_THAT(r.metrics.seabed_clearance_min, WithinAbs(-penetration, 1e-5));
}
