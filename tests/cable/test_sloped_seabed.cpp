// SPDX-License-Identifier: MIT
// A grounded mooring line on a sloped, frictionless seabed against the closed-form elastic catenary that
// leaves the slope tangentially.
#include <Eigen/Dense>
#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "seacable/cable/statics.hpp"
#include "seacable/waves/water_kinematics.hpp"

using Catch::Matchers::WithinRel;
using namespace seacable;

namespace {

/// The closed form. In the vertical plane of the line, X horizontal from the anchor towards the fairlead
/// and Z up, the seabed rises towards the fairlead at the angle alpha. With w the wet weight and EA the
/// axial stiffness per unstretched metre:
/// - Grounded part (unstretched length L_g, from the anchor): it lies straight along the slope. The bed is
///   frictionless and pushes only along its normal, which takes w cos(alpha); along the slope the tension
///   carries the rest, dT/ds = w sin(alpha), so T rises linearly from the anchor's T_A to the touchdown's
///   T_TD. At the touchdown the line leaves the bed tangentially, so the suspended part starts along the
///   slope and its horizontal tension H (constant above the bed: no horizontal load there) gives
///   T_TD = H / cos(alpha), T_A = T_TD - w sin(alpha) L_g. Stretched, the part is
///   L_g (1 + (T_A + T_TD) / (2 EA)) long.
/// - Suspended part (unstretched L_s, s from the touchdown): vertical force V(s) = H tan(alpha) + w s, and
///   the elastic catenary dX/ds = H / T + H / EA, dZ/ds = V / T + V / EA with T = sqrt(H^2 + V^2) gives
///     X_s = (H / w) [asinh(V_F / H) - asinh(tan alpha)] + H L_s / EA,
///     Z_s = (H / w) [sqrt(1 + (V_F / H)^2) - sqrt(1 + tan^2 alpha)] + (H tan(alpha) L_s + w L_s^2 / 2) / EA,
///   V_F = H tan(alpha) + w L_s at the fairlead.
/// Closure: the fairlead at (X_F, Z_F) = stretched L_g (cos alpha, sin alpha) + (X_s, Z_s), with
/// L_g + L_s = L; two equations in H and L_s, solved by Newton. With alpha = 0 this is the grounded
/// elastic catenary of tests/cable/reference/catenary.hpp.
struct SlopedCatenary {
  double horizontal, suspended, grounded, top_tension, anchor_tension;
};

SlopedCatenary sloped_catenary(double length, double w, double ea, double alpha, double xf, double zf) {
  const double ta = std::tan(alpha);
  const auto fairlead = [&](const Eigen::Vector2d& u) -> Eigen::Vector2d {
    const double h = u[0], ls = u[1], lg = length - ls;
    const double vf = h * ta + w * ls;
    const double t_td = h / std::cos(alpha), t_a = t_td - w * std::sin(alpha) * lg;
    const double ground = lg * (1.0 + 0.5 * (t_a + t_td) / ea);
    const double xs = h / w * (std::asinh(vf / h) - std::asinh(ta)) + h * ls / ea;
    const double zs =
        h / w * (std::hypot(1.0, vf / h) - std::hypot(1.0, ta)) + (h * ta * ls + 0.5 * w * ls * ls) / ea;
    return Eigen::Vector2d(ground * std::cos(alpha) + xs, ground * std::sin(alpha) + zs);
  };
  Eigen::Vector2d u(w * 100.0, 0.4 * length);  // H = w a with a = 100 m, 40 % of the line suspended
  for (int it = 0; it < 100; ++it) {
    const Eigen::Vector2d miss = fairlead(u) - Eigen::Vector2d(xf, zf);
    if (miss.norm() < 1e-12 * length) break;
    Eigen::Matrix2d jac;
    for (int k = 0; k < 2; ++k) {
      Eigen::Vector2d du = Eigen::Vector2d::Zero();
      du[k] = 1e-7 * std::abs(u[k]);
      jac.col(k) = (fairlead(u + du) - fairlead(u - du)) / (2.0 * du[k]);
    }
    Eigen::Vector2d step = -jac.partialPivLu().solve(miss);
    REQUIRE(step.allFinite());
    while (u[0] + step[0] <= 0.0 || u[1] + step[1] <= 0.0 || u[1] + step[1] >= length)
      step *= 0.5;  // stay where the closed form holds: H > 0, both parts non-empty
    u += step;
  }
  REQUIRE((fairlead(u) - Eigen::Vector2d(xf, zf)).norm() < 1e-9 * length);
  const double h = u[0], ls = u[1], vf = h * ta + w * ls;
  return {h, ls, length - ls, std::hypot(h, vf), h / std::cos(alpha) - w * std::sin(alpha) * (length - ls)};
}

}  // namespace

TEST_CASE("sloped seabed: a grounded chain matches the catenary leaving a frictionless slope",
          "[cable][statics]") {
  // The chain of the flat-seabed check (94.5 kg/m, d 0.141 m, EA 1e9 N), 400 m from an anchor on a seabed
  // that rises towards the fairlead, 100 m deep under it, to a fairlead at (0, 0, -5): slopes 0 (the flat
  // case, for comparison), 5 and 10 degrees.
  // As the flat-seabed catenary check (issue 3, validation 2); measured: H within 0.25 % (flat), 0.02 % (5
  // deg), 0.03 % (10 deg), top tension within 0.12 %, the grounded length within 0.05 %.
  constexpr double slope_tolerance = 5e-3;
  const double alpha = GENERATE(0.0, 5.0, 10.0) * std::numbers::pi / 180.0;
  const double length = 400.0, ea = 1e9, xa = -350.0;
  model::Model m;
  m.environment.water_depth = 100.0;
  m.environment.gravity = 9.81;
  m.environment.seabed.stiffness = 1e7;  // stiff: the penetration w / k ~ 0.1 mm is negligible
  m.environment.seabed.slope = alpha;
  m.environment.seabed.slope_heading = std::numbers::pi;  // deepens along -x: rises towards the fairlead
  const double za = m.environment.seabed_z(xa, 0.0);
  m.line_types.push_back({.name = "chain", .diameter = 0.141, .mass_per_length = 94.5, .ea = ea, .mbl = 1e7});
  m.points.push_back({.name = "anchor", .kind = model::PointKind::fixed, .position = {xa, 0, za}});
  m.points.push_back({.name = "fairlead", .kind = model::PointKind::fixed, .position = {0, 0, -5}});
  m.lines.push_back({.name = "chain",
                     .line_type = "chain",
                     .end_a = "anchor",
                     .end_b = "fairlead",
                     .length = length,
                     .segments = 50});
  const waves::StillWater water;
  cable::CableSystem system(cable::discretise(m), m.environment, water);
  const auto statics = cable::solve_statics(system);

  const double w = (94.5 - 1025.0 * std::numbers::pi / 4 * 0.141 * 0.141) * 9.81;
  const SlopedCatenary exact = sloped_catenary(length, w, ea, alpha, -xa, -5.0 - za);
  REQUIRE(exact.grounded > 50.0);       // grounded, as intended
  REQUIRE(exact.anchor_tension > 0.0);  // and taut to the anchor (no slack part on the bed)

  const auto& x = system.node_positions();
  const Eigen::Index top = x.cols() - 1;
  const Eigen::Vector3d top_dir = (x.col(top) - x.col(top - 1)).normalized();
  const double horizontal =
      statics.tension[static_cast<Eigen::Index>(statics.tension.size()) - 1] * top_dir.x();
  // Grounded length from the seabed's normal reactions: each grounded metre rests w cos(alpha) on the bed,
  // less the half segment at the anchor, whose load the fixed anchor node takes.
  const Eigen::Vector3d normal(-std::sin(alpha), 0.0, std::cos(alpha));
  double reaction = 0.0;
  const double l0 = length / 50.0;
  for (Eigen::Index i = 1; i < top; ++i) {
    const double penetration = (m.environment.seabed_z(x(0, i), 0.0) - x(2, i)) * normal.z();
    reaction += 1e7 * l0 * std::max(0.0, penetration);
  }
  const double grounded = reaction / (w * std::cos(alpha)) + 0.5 * l0;
  INFO("slope " << alpha * 180.0 / std::numbers::pi << " deg: H " << horizontal << " / " << exact.horizontal
                << " N, top " << system.end_tension(0, true, statics.tension) << " / " << exact.top_tension
                << " N, grounded " << grounded << " / " << exact.grounded << " m; statics in "
                << statics.iterations << " iterations");
  CHECK_THAT(system.end_tension(0, true, statics.tension), WithinRel(exact.top_tension, slope_tolerance));
  CHECK_THAT(horizontal, WithinRel(exact.horizontal, slope_tolerance));
  CHECK_THAT(grounded, WithinRel(exact.grounded, slope_tolerance));
}
