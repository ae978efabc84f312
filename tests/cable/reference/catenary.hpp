// SPDX-License-Identifier: MIT
// Reference solution: the elastic catenary of a mooring line, with or without seabed contact and friction.
#pragma once

// Formulation: J. Jonkman, "Dynamics Modeling and Loads Analysis of an Offshore Floating Wind Turbine",
// NREL/TP-500-41958 (2007), the quasi-static mooring-line equations (implemented as FAST v7's Catenary
// routine, and by MAP++ and MoorPy's catenary()): an elastic line of unstretched length L, wet weight w
// per unstretched metre and stiffness EA, its anchor on a flat seabed with friction coefficient CB. For
// the fully suspended line they are the elastic catenary of H. M. Irvine, "Cable Structures", MIT Press
// (1981). The initial guess is that of A. H. Peyrot and A. M. Goulois, "Analysis of cable structures",
// Computers & Structures 10 (1979) 805-813, as used by Jonkman. Coordinates: x horizontal from anchor to
// fairlead, z up, s the unstretched arc length from the anchor (s = 0) to the fairlead (s = L).

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace seacable::reference {

struct CatenaryLine {
  double length = 0.0;           ///< m: unstretched length L, > 0
  double weight = 0.0;           ///< N/m: wet weight per unstretched metre w, > 0
  double ea = 0.0;               ///< N: axial stiffness EA, > 0
  double seabed_friction = 0.0;  ///< -: seabed friction coefficient CB, >= 0 (0: frictionless)
  /// true: a flat seabed at the anchor's height can carry the line; false: the line hangs free between
  /// its ends (it may sag below the anchor), as for a span between two points in mid-water.
  bool seabed = true;
};

struct CatenarySolution {
  double horizontal_tension = 0.0;  ///< N: H, at the fairlead (and all along the suspended part)
  double vertical_tension = 0.0;    ///< N: V, vertical tension at the fairlead (up on the line's top)
  double top_tension = 0.0;         ///< N: sqrt(H^2 + V^2)
  double anchor_horizontal = 0.0;   ///< N: horizontal tension at the anchor (H less the seabed friction)
  double anchor_vertical = 0.0;     ///< N: V - w L when suspended, > 0 pulls the anchor up, < 0 the line
                                    ///< leaves the anchor downwards (sags below it); 0 on the seabed
  double anchor_tension = 0.0;      ///< N: magnitude of the tension at the anchor
  double seabed_length = 0.0;       ///< m: unstretched length on the seabed, L_B = L - V / w; 0 if suspended
  double touchdown_x = 0.0;  ///< m: horizontal distance anchor to touchdown (stretched); 0 if suspended
  int iterations = 0;        ///< Newton iterations used
};

/// Position and tension at one point of the profile.
struct CatenaryPoint {
  double x = 0.0;        ///< m: horizontal distance from the anchor
  double z = 0.0;        ///< m: height above the anchor
  double tension = 0.0;  ///< N: effective tension
};

namespace detail {

/// Whether the fairlead tension (h, v) leaves part of the line on the seabed.
inline bool touches_seabed(const CatenaryLine& line, double v) {
  return line.seabed && v < line.weight * line.length;
}

/// Fairlead position (x, z) for fairlead tension (h, v), and its Jacobian d(x, z)/d(h, v) (the closure
/// equations of Jonkman 2007 and their derivatives).
inline void closure(const CatenaryLine& line, double h, double v, Eigen::Vector2d& pos,
                    Eigen::Matrix2d& jac) {
  const double L = line.length, w = line.weight, ea = line.ea, cb = line.seabed_friction;
  const double a = v / h, sa = std::hypot(1.0, a);
  if (!touches_seabed(line, v)) {
    const double b = (v - w * L) / h, sb = std::hypot(1.0, b);
    pos(0) = h / w * (std::asinh(a) - std::asinh(b)) + h * L / ea;
    pos(1) = h / w * (sa - sb) + (v * L - 0.5 * w * L * L) / ea;
    jac(0, 0) = (std::asinh(a) - std::asinh(b) - a / sa + b / sb) / w + L / ea;
    jac(0, 1) = (1.0 / sa - 1.0 / sb) / w;
    jac(1, 0) = jac(0, 1);
    jac(1, 1) = (a / sa - b / sb) / w + L / ea;
    return;
  }
  const double lb = L - v / w;
  pos(0) = lb + h / w * std::asinh(a) + h * L / ea;
  pos(1) = h / w * (sa - 1.0) + v * v / (2.0 * ea * w);
  jac(0, 0) = (std::asinh(a) - a / sa) / w + L / ea;
  jac(0, 1) = (1.0 / sa - 1.0) / w;
  jac(1, 0) = jac(0, 1);
  jac(1, 1) = a / (w * sa) + v / (ea * w);
  if (cb > 0.0) {  // friction: the seabed part loses tension cb w per metre towards the anchor
    const double d = lb - h / (cb * w);  // unstretched length of the slack (zero-tension) seabed part
    pos(0) += cb * w / (2.0 * ea) * (-lb * lb + d * std::max(d, 0.0));
    if (d > 0.0) {
      jac(0, 0) += -d / ea;
      jac(0, 1) += h / (w * ea);
    } else {
      jac(0, 1) += cb * lb / ea;
    }
  }
}

/// One damped Newton step on the closure equations for the fairlead at `target`: the full step, halved
/// until H stays above a tenth of its value (V > 0 on the seabed) and the miss `res` decreases. Updates
/// (h, v) with their position, Jacobian and miss; leaves them unchanged if no step reduces the miss.
inline void newton_step(const CatenaryLine& line, const Eigen::Vector2d& target, double& h, double& v,
                        Eigen::Vector2d& pos, Eigen::Matrix2d& jac, double& res) {
  const Eigen::Vector2d step = -jac.partialPivLu().solve(pos - target);
  double alpha = 1.0;
  for (int k = 0; k < 60; ++k, alpha *= 0.5) {
    const double hn = h + alpha * step(0), vn = v + alpha * step(1);
    if (hn <= 0.1 * h || (line.seabed && vn <= 0.0)) continue;
    Eigen::Vector2d pn;
    Eigen::Matrix2d jn;
    closure(line, hn, vn, pn, jn);
    const double rn = (pn - target).norm();
    if (rn < res) {
      h = hn, v = vn, pos = pn, jac = jn, res = rn;
      return;
    }
  }
}

}  // namespace detail

/// Fairlead position (x, z) relative to the anchor produced by fairlead tension (h, v): the closure
/// equations' left-hand side.
[[nodiscard]] inline Eigen::Vector2d catenary_fairlead(const CatenaryLine& line, double h, double v) {
  Eigen::Vector2d pos;
  Eigen::Matrix2d jac;
  detail::closure(line, h, v, pos, jac);
  return pos;
}

/// Point of the profile at unstretched arc length s in [0, L] from the anchor, for `sol` solved on `line`.
[[nodiscard]] inline CatenaryPoint catenary_point(const CatenaryLine& line, const CatenarySolution& sol,
                                                  double s) {
  if (!(s >= 0.0 && s <= line.length)) throw std::domain_error("catenary_point: s outside [0, L]");
  const double w = line.weight, ea = line.ea, cb = line.seabed_friction;
  const double h = sol.horizontal_tension, lb = sol.seabed_length;
  if (lb > 0.0) {
    // Seabed part: taut from s0 (where friction has used up the tension) to the touchdown point.
    const double s0 = cb > 0.0 ? std::max(lb - h / (cb * w), 0.0) : 0.0;
    const auto on_seabed = [&](double u) -> CatenaryPoint {
      if (u < s0) return {u, 0.0, 0.0};
      return {u + (h * (u - s0) + 0.5 * cb * w * ((u - lb) * (u - lb) - (s0 - lb) * (s0 - lb))) / ea, 0.0,
              h + cb * w * (u - lb)};
    };
    if (s <= lb) return on_seabed(s);
    const double p = s - lb, vp = w * p;  // suspended length above the touchdown point, its vertical tension
    return {on_seabed(lb).x + h / w * std::asinh(vp / h) + h * p / ea,
            h / w * (std::hypot(1.0, vp / h) - 1.0) + w * p * p / (2.0 * ea), std::hypot(h, vp)};
  }
  const double va = sol.anchor_vertical, vs = va + w * s;
  return {h / w * (std::asinh(vs / h) - std::asinh(va / h)) + h * s / ea,
          h / w * (std::hypot(1.0, vs / h) - std::hypot(1.0, va / h)) + (va * s + 0.5 * w * s * s) / ea,
          std::hypot(h, vs)};
}

/// Solves the closure equations for the fairlead at horizontal distance x > 0 and height z above the
/// anchor (z > 0 when `line.seabed`). Newton's method with a backtracking step, from the Peyrot & Goulois
/// guess; converged when the fairlead misses (x, z) by less than 1e-12 L. Throws std::domain_error for a
/// slack line (part of it would lie on the seabed with no tension: x <= L - the hanging length) or bad
/// input, std::runtime_error if Newton does not converge.
[[nodiscard]] inline CatenarySolution solve_catenary(const CatenaryLine& line, double x, double z) {
  const double L = line.length, w = line.weight, ea = line.ea;
  if (!(L > 0.0 && w > 0.0 && ea > 0.0 && line.seabed_friction >= 0.0 && x > 0.0))
    throw std::domain_error("solve_catenary: need L, w, EA, x > 0 and CB >= 0");
  if (line.seabed) {
    if (!(z > 0.0)) throw std::domain_error("solve_catenary: the fairlead must be above the seabed");
    const double hanging = 2.0 * z / (1.0 + std::sqrt(1.0 + 2.0 * w * z / ea));  // vertical, H = 0
    if (hanging < L && x <= L - hanging)
      throw std::domain_error("solve_catenary: slack line, the seabed part would carry no tension");
  }
  // Peyrot & Goulois (1979) guess, as in Jonkman (2007).
  const double lambda = (x * x + z * z >= L * L) ? 0.2 : std::sqrt(3.0 * ((L * L - z * z) / (x * x) - 1.0));
  double h = std::max(std::abs(0.5 * w * x / lambda), 1e-6 * w * L);
  double v = 0.5 * w * (z / std::tanh(lambda) + L);
  const Eigen::Vector2d target(x, z);
  const double tol = 1e-12 * L;
  Eigen::Vector2d pos;
  Eigen::Matrix2d jac;
  detail::closure(line, h, v, pos, jac);
  double res = (pos - target).norm();
  int it = 0;
  for (; res > tol; ++it) {
    if (it == 100) {
      std::ostringstream msg;
      msg << "solve_catenary: no convergence after " << it << " iterations, residual " << res << " m";
      throw std::runtime_error(msg.str());
    }
    detail::newton_step(line, target, h, v, pos, jac, res);
  }
  detail::newton_step(line, target, h, v, pos, jac, res);  // polish: taken only if it reduces the miss
  CatenarySolution sol;
  sol.horizontal_tension = h;
  sol.vertical_tension = v;
  sol.top_tension = std::hypot(h, v);
  sol.iterations = it;
  if (detail::touches_seabed(line, v)) {
    sol.seabed_length = L - v / w;
    sol.anchor_horizontal = std::max(h - line.seabed_friction * w * sol.seabed_length, 0.0);
    sol.anchor_vertical = 0.0;
    sol.touchdown_x = catenary_point(line, sol, sol.seabed_length).x;
  } else {
    sol.anchor_horizontal = h;
    sol.anchor_vertical = v - w * L;
  }
  sol.anchor_tension = std::hypot(sol.anchor_horizontal, sol.anchor_vertical);
  return sol;
}

}  // namespace seacable::reference
