// SPDX-License-Identifier: MIT
// Reference solution: a body sinking from rest in still water under quadratic drag.
#pragma once

// (M + Ma) dv/dt = W - (1/2) rho Cd A v |v|, v(0) = 0, v positive downwards, W the wet weight
// (weight less buoyancy). With g_eff = W / (M + Ma) and the terminal velocity v_t = sqrt(2 W / (rho Cd A)),
// the equation is dv/dt = g_eff (1 - (v / v_t)^2), whose solution from rest is
//   v(t) = v_t tanh(g_eff t / v_t),   distance(t) = (v_t^2 / g_eff) ln cosh(g_eff t / v_t),
// J. R. Taylor, "Classical Mechanics", University Science Books (2005), Sec. 2.4 (vertical motion with
// quadratic drag), here with the added mass Ma in the inertia (J. N. Newman, "Marine Hydrodynamics",
// MIT Press (1977), on added mass). A buoyant body (W < 0) rises: v_t, v and the distance are then negative
// and the same formulas hold. In seacable's z-up frame the body's vertical velocity is -v.

#include <cmath>
#include <stdexcept>

namespace seacable::reference {

struct FallingBody {
  double mass = 0.0;              ///< kg: M, > 0
  double added_mass = 0.0;        ///< kg: Ma in the direction of travel, >= 0
  double wet_weight = 0.0;        ///< N: weight less buoyancy, W (negative: buoyant)
  double drag_coefficient = 0.0;  ///< -: Cd on the area A, > 0
  double area = 0.0;              ///< m^2: A, projected normal to the motion, > 0
  double water_density = 1025.0;  ///< kg/m^3: rho, > 0
};

namespace detail {
inline void check(const FallingBody& b) {
  if (!(b.mass > 0.0 && b.added_mass >= 0.0 && b.drag_coefficient > 0.0 && b.area > 0.0 &&
        b.water_density > 0.0))
    throw std::domain_error("FallingBody: need M, Cd, A, rho > 0 and Ma >= 0");
}
}  // namespace detail

/// Terminal velocity v_t [m/s], downwards positive: sign(W) sqrt(2 |W| / (rho Cd A)).
[[nodiscard]] inline double terminal_velocity(const FallingBody& b) {
  detail::check(b);
  return std::copysign(
      std::sqrt(2.0 * std::abs(b.wet_weight) / (b.water_density * b.drag_coefficient * b.area)),
      b.wet_weight);
}

/// Velocity v(t) [m/s], downwards positive, at time t >= 0 [s] after release from rest.
[[nodiscard]] inline double fall_velocity(const FallingBody& b, double t) {
  const double vt = terminal_velocity(b);
  if (vt == 0.0) return 0.0;
  const double g_eff = b.wet_weight / (b.mass + b.added_mass);
  return vt * std::tanh(g_eff * t / vt);
}

/// Distance travelled [m], downwards positive, at time t >= 0 [s] after release from rest.
[[nodiscard]] inline double fall_distance(const FallingBody& b, double t) {
  const double vt = terminal_velocity(b);
  if (vt == 0.0) return 0.0;
  const double g_eff = b.wet_weight / (b.mass + b.added_mass), u = g_eff * t / vt;  // u >= 0
  // ln cosh(u), accurate for small u (cosh u - 1 = 2 sinh^2(u / 2)) and without overflow for large u.
  const double sh = std::sinh(0.5 * u);
  const double log_cosh =
      u < 1.0 ? std::log1p(2.0 * sh * sh) : u + std::log1p(std::exp(-2.0 * u)) - std::log(2.0);
  return vt * vt / g_eff * log_cosh;
}

}  // namespace seacable::reference
