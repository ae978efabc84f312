// SPDX-License-Identifier: MIT
// Checks of the elastic catenary reference: closure, the equilibrium ODE, the inextensible and weightless
// limits, and MoorPy's regression cases.
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <vector>

#include "reference/catenary.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using seacable::reference::CatenaryLine;
using seacable::reference::CatenarySolution;

namespace {

/// Closure to 1e-10 L, with margin: Newton stops below 1e-12 L and reaches ~1e-15 L.
constexpr double kClosureTol = 1e-10;
/// RK4 with 4000 steps per piece on a profile whose curvature scale H / w is >= 80 m: truncation ~1e-12 L.
constexpr double kOdeTol = 1e-9;

struct Case {
  CatenaryLine line;
  double x, z;
};

/// Mooring chain of MoorPy's tests (L 500 m, w 800 N/m) with a realistic EA, in several regimes.
std::vector<Case> regimes() {
  const double ea = 7.51e8;
  return {
      {{500.0, 800.0, ea, 0.0, true}, 400.0, 200.0},    // on the seabed, frictionless
      {{500.0, 800.0, ea, 1.0, true}, 400.0, 200.0},    // on the seabed, friction leaves a slack part
      {{500.0, 800.0, ea, 0.05, true}, 420.0, 200.0},   // friction, taut to the anchor
      {{500.0, 800.0, ea, 0.0, true}, 450.0, 200.0},    // suspended, pulls the anchor up
      {{500.0, 800.0, ea, 0.0, false}, 300.0, 100.0},   // no seabed: sags below the anchor
      {{500.0, 800.0, ea, 0.0, false}, 300.0, -150.0},  // no seabed, fairlead below the anchor
      {{100.0, 100.0, 1e7, 0.0, true}, 90.0, 50.0},     // taut: the chord (103 m) exceeds L
  };
}

/// Fairlead position from RK4 on the elastic cable's equilibrium ODE, dr/ds = (1 + T/EA) T_vec / T, with
/// the tension from force balance alone: above touchdown (T_x, T_z) = (H, V - w (L - s)); on the seabed
/// T_z = 0 and friction takes CB w per metre off T_x towards the anchor, T_x >= 0. Each smooth piece is
/// integrated separately. Returns the positions at s = 0, L/10, ..., L.
std::vector<Eigen::Vector2d> integrate_profile(const CatenaryLine& l, double h, double v) {
  const double w = l.weight, cb = l.seabed_friction;
  const double s_td = (l.seabed && v < w * l.length) ? l.length - v / w : 0.0;  // where T_z would vanish
  const auto slope = [&](double s) -> Eigen::Vector2d {
    Eigen::Vector2d t(h, v - w * (l.length - s));
    if (s < s_td) t = Eigen::Vector2d(std::max(h - cb * w * (s_td - s), 0.0), 0.0);
    const double tn = t.norm();
    if (tn == 0.0) return {1.0, 0.0};  // slack on the seabed: lies straight
    return t / tn + t / l.ea;
  };
  std::vector<double> breaks{0.0, s_td};
  if (cb > 0.0 && s_td > 0.0) breaks.push_back(std::max(s_td - h / (cb * w), 0.0));
  for (int k = 1; k <= 10; ++k)
    breaks.push_back(0.1 * k * l.length);
  std::sort(breaks.begin(), breaks.end());
  Eigen::Vector2d r(0.0, 0.0);
  std::vector<Eigen::Vector2d> out{r};
  for (std::size_t i = 1; i < breaks.size(); ++i) {
    const int n = 4000;
    const double ds = (breaks[i] - breaks[i - 1]) / n;
    for (int j = 0; j < n; ++j) {  // dr/ds depends on s only: RK4 reduces to Simpson's rule
      const double s = breaks[i - 1] + j * ds;
      r += ds / 6.0 * (slope(s) + 4.0 * slope(s + 0.5 * ds) + slope(s + ds));
    }
    for (int k = 1; k <= 10; ++k)
      if (breaks[i] == 0.1 * k * l.length) out.push_back(r);
  }
  return out;
}

}  // namespace

TEST_CASE("catenary: the solution satisfies the closure equations", "[reference]") {
  const double cb = GENERATE(0.0, 0.3);
  const bool seabed = GENERATE(true, false);
  const double x = GENERATE(302.0, 320.0, 380.0, 440.0, 460.0, 480.0);
  const double z = 200.0;
  const CatenaryLine line{500.0, 800.0, 7.51e8, cb, seabed};
  INFO("x " << x << ", CB " << cb << ", seabed " << seabed);
  const CatenarySolution sol = seacable::reference::solve_catenary(line, x, z);
  const Eigen::Vector2d miss =
      seacable::reference::catenary_fairlead(line, sol.horizontal_tension, sol.vertical_tension) -
      Eigen::Vector2d(x, z);
  CHECK(miss.norm() <= kClosureTol * line.length);
  CHECK(sol.horizontal_tension > 0.0);
  CHECK_THAT(sol.top_tension, WithinRel(std::hypot(sol.horizontal_tension, sol.vertical_tension), 1e-15));
  // Vertical balance: the suspended part weighs V - V_anchor.
  const double suspended = line.length - sol.seabed_length;
  CHECK_THAT(sol.vertical_tension - sol.anchor_vertical, WithinRel(line.weight * suspended, 1e-12));
}

TEST_CASE("catenary: Newton converges on extreme geometry", "[reference]") {
  constexpr double ea = 7.51e8;
  const auto c = GENERATE(Case{{500.0, 800.0, ea, 0.0, true}, 300.05, 200.0},   // 3 cm from slack, H = 2 N
                          Case{{500.0, 800.0, ea, 0.3, true}, 300.1, 200.0},    // near slack, with friction
                          Case{{500.0, 800.0, ea, 0.0, true}, 499.5, 1.0},      // nearly flat on the seabed
                          Case{{500.0, 800.0, ea, 0.0, true}, 470.0, 200.0},    // 2 % strain, H = 15 MN
                          Case{{500.0, 800.0, 1e5, 0.0, true}, 1000.0, 200.0},  // rubber: 65 % strain
                          Case{{500.0, 800.0, ea, 0.0, false}, 1.0, 200.0},  // ends nearly above each other
                          Case{{500.0, 800.0, ea, 0.0, false}, 1.0, -200.0});
  INFO("x " << c.x << ", z " << c.z << ", CB " << c.line.seabed_friction << ", EA " << c.line.ea);
  const CatenarySolution sol = seacable::reference::solve_catenary(c.line, c.x, c.z);
  const Eigen::Vector2d miss =
      seacable::reference::catenary_fairlead(c.line, sol.horizontal_tension, sol.vertical_tension) -
      Eigen::Vector2d(c.x, c.z);
  CHECK(miss.norm() <= kClosureTol * c.line.length);
  CHECK(sol.iterations <= 20);
}

TEST_CASE("catenary: integrating the equilibrium ODE reproduces the profile", "[reference]") {
  const auto c = GENERATE(from_range(regimes()));
  const auto& l = c.line;
  const CatenarySolution sol = seacable::reference::solve_catenary(l, c.x, c.z);
  INFO("x " << c.x << ", z " << c.z << ", CB " << l.seabed_friction << ", seabed " << l.seabed << ", H "
            << sol.horizontal_tension << ", V " << sol.vertical_tension << ", L_B " << sol.seabed_length);
  const auto ode = integrate_profile(l, sol.horizontal_tension, sol.vertical_tension);
  REQUIRE(ode.size() == 11);
  CHECK((ode.back() - Eigen::Vector2d(c.x, c.z)).norm() <= kOdeTol * l.length);
  for (int k = 0; k <= 10; ++k) {
    const auto p = seacable::reference::catenary_point(l, sol, 0.1 * k * l.length);
    CHECK((ode[k] - Eigen::Vector2d(p.x, p.z)).norm() <= kOdeTol * l.length);
  }
  const auto top = seacable::reference::catenary_point(l, sol, l.length);
  const auto bottom = seacable::reference::catenary_point(l, sol, 0.0);
  CHECK_THAT(top.tension, WithinRel(sol.top_tension, 1e-14));
  CHECK_THAT(bottom.tension, WithinAbs(sol.anchor_tension, 1e-14 * sol.top_tension));
  if (sol.seabed_length > 0.0) {
    const auto td = seacable::reference::catenary_point(l, sol, sol.seabed_length);
    CHECK_THAT(td.x, WithinRel(sol.touchdown_x, 1e-15));
    CHECK(td.z == 0.0);
  }
}

TEST_CASE("catenary: a very stiff line is the inextensible catenary", "[reference]") {
  // Inextensible catenary with parameter a = H / w and vertex at the origin: z = a (cosh(x / a) - 1), arc
  // length a sinh(x / a) from the vertex. EA = 1e17 N leaves strains of 4e-12 (at
  // 1e15 the elastic stretch already moves the anchor tension of the steep suspended case by 2e-8).
  const double w = 800.0, a = 100.0, ea = 1e17, tol = 1e-8;
  SECTION("resting on the seabed: the vertex is the touchdown point") {
    const double xt = 150.0, ls = a * std::sinh(xt / a), length = 500.0;
    const CatenaryLine line{length, w, ea, 0.0, true};
    const auto sol =
        seacable::reference::solve_catenary(line, length - ls + xt, a * (std::cosh(xt / a) - 1.0));
    CHECK_THAT(sol.horizontal_tension, WithinRel(w * a, tol));
    CHECK_THAT(sol.vertical_tension, WithinRel(w * ls, tol));
    CHECK_THAT(sol.seabed_length, WithinRel(length - ls, tol));
    CHECK_THAT(sol.touchdown_x, WithinRel(length - ls, tol));
    CHECK_THAT(sol.anchor_tension, WithinRel(w * a, tol));
    const auto mid = seacable::reference::catenary_point(line, sol, length - 0.5 * ls);
    const double xm = a * std::asinh(0.5 * ls / a);  // half the suspended arc, from the vertex
    CHECK_THAT(mid.x - sol.touchdown_x, WithinRel(xm, tol));
    CHECK_THAT(mid.z, WithinRel(a * (std::cosh(xm / a) - 1.0), tol));
  }
  SECTION("suspended, the vertex beyond the anchor (xa > 0) or between the ends (xa < 0)") {
    const double xa = GENERATE(50.0, -100.0), xb = 250.0;
    const double length = a * (std::sinh(xb / a) - std::sinh(xa / a));
    const CatenaryLine line{length, w, ea, 0.0, xa > 0.0};
    const auto sol =
        seacable::reference::solve_catenary(line, xb - xa, a * (std::cosh(xb / a) - std::cosh(xa / a)));
    CHECK_THAT(sol.horizontal_tension, WithinRel(w * a, tol));
    CHECK_THAT(sol.vertical_tension, WithinRel(w * a * std::sinh(xb / a), tol));
    CHECK_THAT(sol.anchor_vertical, WithinRel(w * a * std::sinh(xa / a), tol));
    CHECK(sol.seabed_length == 0.0);
  }
}

TEST_CASE("catenary: a light taut line is a straight elastic bar", "[reference]") {
  // Weightless limit: T = EA (d / L - 1) along the chord d. Weight adds the sag extension: a parabola of
  // sag f = q d^2 / (8 T) under the load q = w L cos(theta) / d normal to the chord is 8 f^2 / (3 d) longer
  // than the chord, delta = (w L cos(theta))^2 d / (24 T^2), so the tension grows by EA delta / L: here
  // 1.2e-7 of T, second order in w.
  const double length = 100.0, ea = 1e7, x = 90.0, z = 50.0, d = std::hypot(x, z);
  const double t = ea * (d / length - 1.0);
  const CatenaryLine line{length, 1.0, ea, 0.0, true};
  const auto sol = seacable::reference::solve_catenary(line, x, z);
  CHECK_THAT(sol.horizontal_tension, WithinRel(t * x / d, 1e-6));
  // Mean of the end tensions: the weight is shared between the ends, V_top - V_anchor = w L.
  CHECK_THAT(0.5 * (sol.top_tension + sol.anchor_tension), WithinRel(t, 1e-6));
  CHECK_THAT(sol.vertical_tension - sol.anchor_vertical, WithinRel(line.weight * length, 1e-12));
  const double wn = line.weight * length * x / d, delta = wn * wn * d / (24.0 * t * t);
  CHECK_THAT(sol.horizontal_tension / (t * x / d) - 1.0, WithinRel(ea * delta / (length * t), 0.1));
}

TEST_CASE("catenary: MoorPy's regression cases", "[reference]") {
  // NREL/MoorPy tests/test_catenary.py (commit 9191d18): inputs x, z, L, EA, w, CB and MoorPy's results
  // fAH, fAV (anchor), fBH, fBV (fairlead), LBot. MoorPy's CB < 0 means the seabed is |CB| below the
  // anchor, out of reach here: no seabed. MoorPy solves to Tol = 1e-6 (its fairlead H differs by 7e-8
  // between cases 1-3, which only friction distinguishes), hence 1e-6 relative.
  struct Moorpy {
    double x, z, length, ea, w, cb, anchor_h, anchor_v, fair_h, fair_v, seabed_length;
  };
  const auto m = GENERATE(Moorpy{400, 200, 500, 7.51e12, 800, 5.0, 0.0, 0.0, 96643.43501616362,
                                 237751.75997440016, 202.81030003199982},
                          Moorpy{400, 200, 500, 7.51e12, 800, 0.0, 96643.42815934008, 0.0, 96643.42815934008,
                                 237751.75535996316, 202.81030580004602},
                          Moorpy{400, 200, 500, 7.51e12, 800, 0.1, 80418.60434855078, 0.0, 96643.42877136687,
                                 237751.75577183915, 202.81030528520108},
                          Moorpy{400, 200, 500, 7.51e12, 200, -372.7, 43694.580989249596, -22365.599350216216,
                                 43694.580989249596, 77634.40064978378, 0.0},
                          Moorpy{89.9, 59.2, 130, 7.51e8, 881.05, -372.7, 31373.229006023103,
                                 -26650.341270116318, 31373.229006023103, 87886.15872988368, 0.0});
  const double tol = 1e-6;
  const CatenaryLine line{m.length, m.w, m.ea, std::max(m.cb, 0.0), m.cb >= 0.0};
  const auto sol = seacable::reference::solve_catenary(line, m.x, m.z);
  CHECK_THAT(sol.horizontal_tension, WithinRel(m.fair_h, tol));
  CHECK_THAT(sol.vertical_tension, WithinRel(m.fair_v, tol));
  CHECK_THAT(sol.anchor_horizontal, WithinAbs(m.anchor_h, tol * m.fair_h));
  CHECK_THAT(sol.anchor_vertical, WithinAbs(m.anchor_v, tol * m.fair_v));
  CHECK_THAT(sol.seabed_length, WithinAbs(m.seabed_length, tol * m.length));
}

TEST_CASE("catenary: a slack line and bad input are refused", "[reference]") {
  const CatenaryLine line{500.0, 800.0, 7.51e8, 0.0, true};
  CHECK_THROWS_AS(seacable::reference::solve_catenary(line, 299.0, 200.0), std::domain_error);
  CHECK_THROWS_AS(seacable::reference::solve_catenary(line, 400.0, 0.0), std::domain_error);
  CHECK_THROWS_AS(seacable::reference::solve_catenary(line, 0.0, 200.0), std::domain_error);
}
