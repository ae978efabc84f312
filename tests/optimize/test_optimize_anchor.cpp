// SPDX-License-Identifier: MIT
// The issue's physical optimum: the net buoyancy of one buoy at a given arc length of the seed-001
// mooring line that just lifts the line off the seabed (zero vertical force on the anchor), found by
// `seacable optimize`'s whole path (study file, model per design, statics and dynamics, the anchor force
// metric, NLopt) and compared with the two-piece elastic catenary.
#include <catch2/catch.hpp>
#include <numbers>

#include "cable/reference/catenary.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/optimize_runs.hpp"

using namespace seacable;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// Mavrakos & Chatjigeorgiou (1997; ../shared/reference/seed-001-digest.md, Table 1): 3000 m of wire,
// 94.5 kg/m, d 0.141 m, EA 1e9 N, anchored on the seabed at 375 m, the fairlead held 2990 m away (the
// horizontal top tension is about 7.8 MN without buoys, and 0.18 MN of the line's weight then rests on the
// seabed near the anchor). One buoy of Table 2's Type I mass at 2100 m (their first location). The least
// buoy whose line pulls the anchor no more downwards: minimise the anchor's vertical force with it at least
// zero, so the optimum is the buoy at which the line leaves the anchor horizontally.
constexpr const char* anchor_study = R"(
title = "the buoy that lifts the seed-001 line off the seabed"
[environment]
water_depth = 375.0
[[line_types]]
name = "wire"
diameter = 0.141
mass_per_length = 94.5
ea = 1.0e9
mbl = 2.0e7
axial_damping_ratio = 0.2
[[points]]
name = "anchor"
kind = "fixed"
position = [0.0, 0.0, -375.0]
[[points]]
name = "fairlead"
kind = "fixed"
position = [2990.0, 0.0, 0.0]
[[lines]]
name = "mooring"
line_type = "wire"
end_a = "anchor"
end_b = "fairlead"
length = 3000.0
segments = 60
[[buoys]]
name = "buoy"
line = "mooring"
arc_length = 2100.0
mass = 29651.0
volume = 100.0
[simulation]
duration = 1.0
[study]
name = "anchor uplift"
realisations = 1
[optimize]
algorithm = "LN_COBYLA"
max_evaluations = 60
xtol_rel = 1e-7
[[optimize.variables]]
path = "buoys[buoy].volume"
bounds = [60.0, 250.0]
start = 100.0
[optimize.objective]
metric = "anchor_vertical_force_mean"
statistic = "mean"
[[optimize.constraints]]
metric = "anchor_vertical_force_min"
statistic = "mean"
require = "at_least"
limit = 0.0
)";

/// The elastic catenary of the line with a point buoyancy B at arc length s_b and no vertical force at
/// the anchor. With V = 0 at the anchor the lower piece (0 .. s_b) is a catenary whose vertex is the anchor:
/// its vertical tension rises from 0 to w s_b. The buoy takes B off it (its vertical force balance), so the
/// upper piece (s_b .. L) runs from w s_b - B to w L - B at the fairlead; H is the same in both (no
/// horizontal load). The two pieces' spans (Irvine's elastic catenary, in reference/catenary.hpp) must
/// add up to the fairlead's offset (x, z): two equations for (H, B), solved by Newton to 1e-12 m.
struct LiftOff {
  double horizontal_tension, net_buoyancy;
};

LiftOff lift_off_buoyancy(double length, double w, double ea, double s_b, double x, double z) {
  using reference::CatenaryLine;
  const CatenaryLine lower{s_b, w, ea, 0.0, false}, upper{length - s_b, w, ea, 0.0, false};
  const auto miss = [&](double h, double b) -> Eigen::Vector2d {
    // catenary_fairlead(piece, H, V at the piece's top): the top's offset from the piece's bottom.
    return reference::catenary_fairlead(lower, h, w * s_b) +
           reference::catenary_fairlead(upper, h, w * length - b) - Eigen::Vector2d(x, z);
  };
  double h = 7.8e6, b = 0.5 * w * length;
  for (int k = 0; k < 50; ++k) {
    const Eigen::Vector2d f = miss(h, b);
    if (f.norm() < 1e-12 * length) break;
    Eigen::Matrix2d jacobian;
    const double dh = 1e-6 * h, db = 1e-6 * w * length;
    jacobian.col(0) = (miss(h + dh, b) - f) / dh;
    jacobian.col(1) = (miss(h, b + db) - f) / db;
    const Eigen::Vector2d step = jacobian.partialPivLu().solve(f);
    h -= step(0), b -= step(1);
  }
  REQUIRE(miss(h, b).norm() < 1e-9 * length);
  return {h, b};
}

}  // namespace

TEST_CASE("optimize: the seed-001 buoy that zeroes the anchor's vertical force, against the catenary",
          "[optimize]") {
  const auto input = io::parse_study(anchor_study, "anchor_uplift.toml");
  const study::Plan plan(input.study);
  const auto settings = io::optimize_settings(input, plan);
  const study::MpiSession one;
  const auto r = optimize::run(one, settings, io::optimize_run_function(input, plan));
  REQUIRE(r.best >= 0);
  const auto& best = r.history[static_cast<std::size_t>(r.best)];
  REQUIRE(best.feasible);

  const double g = 9.80665, rho = 1025.0;  // the model's gravity and water density
  const double w = (94.5 - rho * std::numbers::pi * 0.141 * 0.141 / 4) * g;  // 769.8 N/m submerged
  const auto closed = lift_off_buoyancy(3000.0, w, 1.0e9, 2100.0, 2990.0, 375.0);
  const double buoyancy = (rho * best.x[0] - 29651.0) * g;  // the buoy's net buoyancy at the optimum
  INFO("optimum volume " << best.x[0] << " m^3, net buoyancy " << buoyancy << " N; catenary "
                         << closed.net_buoyancy << " N, H " << closed.horizontal_tension << " N");
  // Measured: +3.2e-4 from the catenary (1.17419 against 1.17381 MN), the lumped-mass discretisation's
  // error with 60 segments of 50 m; the optimiser's own stop (xtol_rel 1e-7) is far below it. 1e-3 leaves
  // three times that, within the issue's 0.5 %.
  constexpr double tolerance = 1e-3;
  CHECK_THAT(buoyancy, WithinRel(closed.net_buoyancy, tolerance));
  // The optimum sits on the constraint: the anchor's vertical force is zero against the line's weight
  // (w L = 2.3 MN), to the optimiser's precision.
  CHECK_THAT(best.objective, WithinAbs(0.0, 1e-4 * w * 3000.0));
}
