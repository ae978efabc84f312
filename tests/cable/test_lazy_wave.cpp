// SPDX-License-Identifier: MIT
// A lazy-wave riser: a line with bending stiffness from a seabed anchor to a hang-off, with distributed
// buoyancy modules (buoys along a stretch) that lift part of it into a hog bend above a sag bend.
#include <catch2/catch.hpp>
#include <string>
#include <vector>

#include "seacable/cable/simulation.hpp"
#include "seacable/waves/water_kinematics.hpp"

using namespace seacable;

namespace {

/// 400 m of a 0.3 m riser (150 kg/m, wet 77.5 kg/m, EA 1e9 N, EI 5e4 N m^2) from an anchor on the seabed
/// at (-200, 0, -200) to a hang-off at (0, 0, -10) heaved 1 m at 10 s; 21 modules every 3 m from arc
/// length 150 to 210 m, each 150 kg with 1 m^3 (net uplift 8.6 kN each, 180 kN in all).
model::Model lazy_wave() {
  model::Model m;
  m.title = "lazy-wave riser";
  m.environment.water_depth = 200.0;
  m.line_types.push_back({.name = "riser",
                          .diameter = 0.3,
                          .mass_per_length = 150.0,
                          .ea = 1e9,
                          .mbl = 1e7,
                          .ei = 5e4,
                          .cd_normal = 1.0,
                          .cd_tangential = 0.0,
                          .ca_normal = 1.0});
  m.points.push_back({.name = "anchor", .kind = model::PointKind::fixed, .position = {-200, 0, -200}});
  m.points.push_back({.name = "hang_off",
                      .kind = model::PointKind::prescribed,
                      .position = {0, 0, -10},
                      .motion = model::RegularMotion{.amplitude = {0, 0, 1.0}, .period = 10.0}});
  m.lines.push_back({.name = "riser",
                     .line_type = "riser",
                     .end_a = "anchor",
                     .end_b = "hang_off",
                     .length = 400.0,
                     .segments = 80});
  for (int k = 0; k <= 20; ++k)
    m.buoys.push_back({.name = "module" + std::to_string(k),
                       .line = "riser",
                       .arc_length = 150.0 + 3.0 * k,
                       .mass = 150.0,
                       .volume = 1.0,
                       .added_mass = 600.0,
                       .drag_area = 0.8,
                       .cd = 1.0});
  m.simulation = {
      .duration = 30.0, .integrator = model::Integrator::implicit, .ramp = 10.0, .output_interval = 0.1};
  return m;
}

}  // namespace

TEST_CASE("lazy-wave riser: statics with a sag and a hog bend, then a dynamic run", "[cable][bending]") {
  const model::Model m = lazy_wave();
  const waves::StillWater water;
  const cable::RunResult r = cable::simulate(m, water);
  INFO(r.message);
  REQUIRE(r.status == cable::RunStatus::ok);
  // The static shape along the line (node positions of the first sample, end A first): it lies on the
  // seabed from the anchor, rises over the modules to a hog bend, falls to a sag bend and rises from
  // there to the hang-off. Buoys are nodes of the line, so the node order is the arc-length order.
  const auto nodes = r.series.node_positions.cols() / 3;
  std::vector<double> z(static_cast<std::size_t>(nodes));
  for (Eigen::Index i = 0; i < nodes; ++i)
    z[static_cast<std::size_t>(i)] = r.series.node_positions(0, 3 * i + 2);
  // From the hang-off down the line: z falls to the sag bend (the first local minimum), rises over the
  // modules to the hog bend (the next local maximum), then falls to the touchdown.
  std::size_t sag = z.size() - 1;
  while (sag > 0 && z[sag - 1] < z[sag])
    --sag;
  std::size_t hog = sag;
  while (hog > 0 && z[hog - 1] > z[hog])
    --hog;
  INFO("sag bend z = " << z[sag] << " m (node " << sag << "), hog bend z = " << z[hog] << " m (node " << hog
                       << "), top tension " << r.static_top_tension << " N, statics iterations "
                       << r.statics.iterations);
  CHECK(z[hog] > z[sag] + 5.0);  // a wave, not a catenary: the hog stands metres above the sag
  CHECK(z[sag] > -200.0 + 1.0);  // the sag bend is suspended
  CHECK(z[hog] < -10.0);         // and the hog bend below the hang-off
  // The anchor end rests on the seabed (a grounded touchdown zone).
  CHECK(z[1] < -200.0 + 0.05);
  CHECK(r.metrics.top_tension_min > 0.0);
}
