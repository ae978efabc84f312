// SPDX-License-Identifier: MIT
// Checks of the sinking body: RK4 on its equation of motion, the free-fall start and the terminal limit.
#include <catch2/catch.hpp>
#include <cmath>

#include "reference/falling_body.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using seacable::reference::FallingBody;

namespace {

/// A 2 t clump weight, 1 m^2 projected, Cd 1.0, Ma 0.5 t; and a buoyancy module rising.
FallingBody clump() {
  return {2000.0, 500.0, 1.6e4, 1.0, 1.0, 1025.0};
}
FallingBody float_module() {
  return {300.0, 450.0, -2.0e3, 0.8, 0.6, 1025.0};
}

}  // namespace

TEST_CASE("falling body: RK4 on the equation of motion follows the closed form", "[reference]") {
  const FallingBody b = GENERATE(clump(), float_module());
  // (M + Ma) dv/dt = W - rho Cd A v |v| / 2, dx/dt = v; RK4 at dt = 1 ms, global error ~ (dt / tau)^4.
  const auto accel = [&](double v) {
    return (b.wet_weight - 0.5 * b.water_density * b.drag_coefficient * b.area * v * std::abs(v)) /
           (b.mass + b.added_mass);
  };
  const double dt = 1e-3;
  double v = 0.0, x = 0.0;
  for (int i = 1; i <= 20000; ++i) {  // 20 s: several time constants v_t / g_eff
    const double k1 = accel(v), k2 = accel(v + 0.5 * dt * k1), k3 = accel(v + 0.5 * dt * k2),
                 k4 = accel(v + dt * k3);
    x += dt * (v + dt / 6.0 * (k1 + k2 + k3));  // exact RK4 update of x for x' = v
    v += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    if (i % 1000 == 0) {
      const double t = i * dt;
      INFO("W " << b.wet_weight << ", t " << t);
      CHECK_THAT(v, WithinRel(seacable::reference::fall_velocity(b, t), 1e-10));
      CHECK_THAT(x, WithinRel(seacable::reference::fall_distance(b, t), 1e-10));
    }
  }
}

TEST_CASE("falling body: free fall at first, the terminal velocity at last", "[reference]") {
  const FallingBody b = GENERATE(clump(), float_module());
  const double vt = seacable::reference::terminal_velocity(b), g_eff = b.wet_weight / (b.mass + b.added_mass);
  // Drag balances the wet weight at v_t.
  CHECK_THAT(0.5 * b.water_density * b.drag_coefficient * b.area * vt * std::abs(vt),
             WithinRel(b.wet_weight, 1e-14));
  // tanh(u) = u - u^3 / 3 and ln cosh(u) = u^2 / 2 - u^4 / 12 with u = g_eff t / v_t: at first the body
  // falls freely under g_eff, drag taking u^2 / 3 of the velocity and u^2 / 6 of the distance (the next
  // terms, 2 u^4 / 15 and 2 u^4 / 45 relative, are 1.3e-13 at u = 1e-3).
  const double u = GENERATE(1e-3, 1e-6), t0 = u * vt / g_eff;
  CHECK_THAT(seacable::reference::fall_velocity(b, t0), WithinRel(g_eff * t0 * (1.0 - u * u / 3.0), 1e-12));
  CHECK_THAT(seacable::reference::fall_distance(b, t0),
             WithinRel(0.5 * g_eff * t0 * t0 * (1.0 - u * u / 6.0), 1e-12));
  // Far on, v = v_t and the distance grows as v_t t - (v_t^2 / g_eff) ln 2.
  const double t1 = 100.0 * vt / g_eff;
  CHECK_THAT(seacable::reference::fall_velocity(b, t1), WithinRel(vt, 1e-15));
  CHECK_THAT(seacable::reference::fall_distance(b, t1),
             WithinRel(vt * t1 - vt * vt / g_eff * std::log(2.0), 1e-14));
  CHECK(seacable::reference::fall_velocity(b, 0.0) == 0.0);
  CHECK_THAT(seacable::reference::fall_distance(b, 0.0), WithinAbs(0.0, 1e-15 * vt * vt / std::abs(g_eff)));
}
