// SPDX-License-Identifier: MIT
// Static equilibrium against closed forms: a vertical line with a payload in still water.
#include <catch2/catch.hpp>
#include <numbers>

#include "seacable/cable/statics.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

// Issue 3, validation 1, asked for 0.1 % (the specification). The lumped line is exact here for any N, so
// what is left is the Newton iteration's and the arithmetic's: measured 3e-14 (top tension) and 1.4e-14
// (elongation) for 1, 10 and 50 segments. The regression tolerance, 1e-11, is 300 times that.
constexpr double vertical_line_specification = 1e-3;
constexpr double vertical_line_tolerance = 1e-11;
static_assert(vertical_line_tolerance < vertical_line_specification);

model::Model vertical_lift(std::int64_t segments) {
  model::Model m;
  m.environment.water_depth = 500.0;
  m.line_types.push_back(
      {.name = "wire", .diameter = 0.047, .mass_per_length = 7.2, .ea = 1.57e7, .mbl = 1.5e6});
  m.points.push_back({.name = "top", .kind = model::PointKind::fixed, .position = {0, 0, -1.0}});
  m.points.push_back({.name = "unit",
                      .kind = model::PointKind::free,
                      .position = {0, 0, -201.0},
                      .mass = 5000.0,
                      .volume = 0.8,
                      .added_mass = {6000, 6000, 8000},
                      .drag_area = {4, 4, 6}});
  m.lines.push_back({.name = "wire",
                     .line_type = "wire",
                     .end_a = "unit",
                     .end_b = "top",
                     .length = 200.0,
                     .segments = segments});
  return m;
}

}  // namespace

TEST_CASE("vertical line with payload: top tension = wet weight, elongation = integral of T / EA",
          "[cable][statics]") {
  const auto segments = GENERATE(1, 10, 50);
  const model::Model m = vertical_lift(segments);
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto result = cable::solve_statics(system);
  INFO("segments " << segments << ", iterations " << result.iterations);

  const double g = m.environment.gravity, rho = m.environment.water_density;
  const double w = (7.2 - rho * std::numbers::pi / 4 * 0.047 * 0.047) * g;  // N/m wet weight of the wire
  const double payload = (5000.0 - rho * 0.8) * g;                          // N wet weight of the unit
  const double L = 200.0;
  // The line's weight is lumped at nodes: the top segment's tension is that of its middle,
  // W_p + w L (1 - 1 / (2 N)); the end tension adds the half segment hanging on the top node.
  const double top_segment = result.tension[result.tension.size() - 1];
  CHECK_THAT(top_segment, WithinRel(payload + w * L * (1.0 - 0.5 / segments), vertical_line_tolerance));
  CHECK_THAT(system.end_tension(0, true, result.tension),
             WithinRel(payload + w * L, vertical_line_tolerance));
  // Continuum elongation (W_p L + w L^2 / 2) / EA; lumping gives exactly that for any N (each segment's
  // tension is the mean of the continuum tension over it).
  const double elongation = (payload * L + 0.5 * w * L * L) / 1.57e7;
  const double payload_depth = -result.x(2, 0);
  CHECK_THAT(payload_depth - 1.0 - L, WithinRel(elongation, vertical_line_tolerance));
  // The straight guess has the line at exactly its length: taut in the tangent, Newton's few steps find
  // the (nearly linear) equilibrium: measured 9, 5 and 5 iterations for 1, 10 and 50 segments. With a
  // slack tangent the first step was a free fall that overstretched the top segment: 9, 17 and 46.
  CHECK(result.iterations <= 12);
}
