// SPDX-License-Identifier: MIT
// Pseudo-transient Newton solution of the static equilibrium.
#include "seacable/cable/statics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <utility>
#include <vector>

#include "body_statics.hpp"
#include "seacable/cable/integrator.hpp"

namespace seacable::cable {
namespace {

StaticsResult lines_from_straight_guess(CableSystem& system, const StaticsOptions& options);

/// Pseudo-transient Newton iterations from `start` to the equilibrium of the system as it is.
StaticsResult relax(CableSystem& system, const Eigen::Matrix3Xd& start, const StaticsOptions& options) {
  const int n = system.free_count();
  StaticsResult result;
  result.x = start;
  Loads loads = system.make_loads();
  BlockSolver solver(n, system.edges());
  BlockSystem matrix;
  matrix.resize(n, system.edges());
  const Eigen::Matrix3Xd still = Eigen::Matrix3Xd::Zero(3, n);

  // Force scale: the heaviest node's weight, so that the tolerance means the same for a wire and a chain;
  // from the first iteration's evaluation (the start's masses), one evaluation of the system fewer.
  double scale = -1.0;

  // Each shift divides h by 4: 20 of them reach 1e-12 h, a pseudo-mass term beyond any stiffness.
  constexpr int max_shifts = 20;
  double h = 1.0;  // s: pseudo time step
  double previous = -1.0;
  Eigen::Matrix3Xd dx(3, n);
  for (int it = 1; it <= options.max_iterations; ++it) {
    system.evaluate(0.0, result.x, still, true, loads);
    if (scale < 0.0) {
      scale = 0.0;
      for (const auto& m : loads.mass)
        scale = std::max(scale, m.trace() / 3.0);
      scale *= system.discretisation().gravity;
    }
    const double residual = loads.force.cwiseAbs().maxCoeff();
    // Switched evolution relaxation: h^2 grows as the residual falls, bounded so the term never vanishes
    // (and from below at 1 ms, unless the shift below needed less).
    if (previous > 0.0)
      h = std::clamp(h * std::sqrt(previous / std::max(residual, 1e-300)), std::min(h, 1e-3), 1e4);
    previous = residual;
    // The pseudo-transient matrix must be positive definite, so that the step is one of damped motion
    // towards lower energy: a compressed beam or a snap-through has an indefinite stiffness, on which a
    // Newton step can head for an unstable equilibrium. Where it is not, the pseudo-mass shift grows
    // (h falls) until it is; the shift then relaxes again as the residual falls.
    matrix.coupling = loads.stiffness.coupling;
    bool definite = false;
    for (int shift = 0; shift < max_shifts && !definite; ++shift) {
      for (int f = 0; f < n; ++f)
        matrix.diagonal[static_cast<std::size_t>(f)] = loads.stiffness.diagonal[static_cast<std::size_t>(f)] +
                                                       loads.mass[static_cast<std::size_t>(f)] / (h * h);
      definite = solver.factorize(matrix).positive_definite();
      if (!definite) h *= 0.25;
    }
    if (!definite)
      throw DivergenceError("statics: no pseudo-time step makes the tangent definite", 0.0, residual);
    dx = loads.force;
    solver.solve(dx);
    // Keep any node from jumping further than a tenth of the system's span in one iteration.
    const double step = dx.cwiseAbs().maxCoeff();
    const double span = std::max(1.0, (result.x.rowwise().maxCoeff() - result.x.rowwise().minCoeff()).norm());
    if (step > 0.1 * span) dx *= 0.1 * span / step;
    result.x += dx;
    if (!result.x.allFinite()) throw DivergenceError("statics diverged", 0.0, residual);
    result.iterations = it;
    result.residual = residual;
    if (residual < options.force_tolerance * scale && step < options.position_tolerance) {
      system.evaluate(0.0, result.x, still, false, loads);
      result.residual = loads.force.cwiseAbs().maxCoeff();
      result.tension = loads.tension;
      return result;
    }
  }
  throw DivergenceError("statics did not converge", 0.0, result.residual);
}

/// Whether x makes a column of a line with bending stiffness: a segment compressed beyond the line's Euler
/// load pi^2 EI / L^2 (pinned ends, the line's length and least EI). That is the straight initial guess of
/// a slack line with EI, which would buckle from there in every mode at once; round-off compression of a
/// straight, unloaded beam is not.
bool buckled_guess(CableSystem& system, const Eigen::Matrix3Xd& x) {
  const auto& segments = system.discretisation().segments;
  // Without EI nothing buckles: no evaluation needed (a tenth of a plumb lift's statics).
  if (std::none_of(segments.begin(), segments.end(), [](const Segment& s) { return s.ei > 0.0; }))
    return false;
  Loads loads = system.make_loads();
  system.evaluate(0.0, x, Eigen::Matrix3Xd::Zero(3, x.cols()), false, loads);
  const Discretisation& d = system.discretisation();
  for (const auto& line : d.line_segments) {
    double length = 0.0, ei = std::numeric_limits<double>::infinity(), compression = 0.0;
    for (const int s : line) {
      const Segment& seg = d.segments[static_cast<std::size_t>(s)];
      length += seg.unstretched_length;
      ei = std::min(ei, seg.ei);
      compression = std::max(compression, -loads.tension[s]);
    }
    if (ei > 0.0 && compression > std::numbers::pi * std::numbers::pi * ei / (length * length)) return true;
  }
  return false;
}

}  // namespace

StaticsResult solve_line_statics(CableSystem& system, const Eigen::Matrix3Xd& start,
                                 const StaticsOptions& options) {
  return relax(system, start, options);
}

StaticsResult solve_statics(CableSystem& system, const StaticsOptions& options) {
  // The equilibrium is that of the mean environment: current, no waves.
  struct StaticScope {
    CableSystem& s;
    explicit StaticScope(CableSystem& system) : s(system) { s.set_static(true); }
    ~StaticScope() { s.set_static(false); }
  } scope(system);
  const auto lines = [&] { return lines_from_straight_guess(system, options); };
  if (system.has_free_bodies()) return solve_body_statics(system, options, lines);
  StaticsResult result = lines();
  result.bodies = system.body_states();
  return result;
}

namespace {

StaticsResult lines_from_straight_guess(CableSystem& system, const StaticsOptions& options) {
  const Eigen::Matrix3Xd start = system.initial_positions();
  if (!buckled_guess(system, start)) return relax(system, start, options);

  // Continuation in EI. The straight guess of a slack line with bending stiffness is a column under
  // EA times its slack (a jumper's 170 m between ends 112 m apart: 34 % of EA), unstable in every mode up
  // to the shortest, so that damped pseudo-time from it would zigzag. Without EI the same line is a
  // tension-only cable, whose statics is robust from the straight guess (slack segments carry nothing);
  // its catenary has every segment near its length and is a near guess for the beam, whose bending then
  // changes the shape only where the curvature is large (the sag bend). Stages EI x {0, 1}.
  auto& segments = system.mutable_discretisation().segments;
  std::vector<double> ei(segments.size());
  for (std::size_t s = 0; s < segments.size(); ++s)
    ei[s] = std::exchange(segments[s].ei, 0.0);
  struct Restore {
    std::vector<Segment>& segments;
    const std::vector<double>& ei;
    ~Restore() {
      for (std::size_t s = 0; s < segments.size(); ++s)
        segments[s].ei = ei[s];
    }
  };
  StaticsResult cable;
  {
    // Setting ei to 0 removes the hinges (and compression) without changing the pattern of edges: the
    // hinge edges stay, with zero blocks.
    const Restore restore{segments, ei};
    cable = relax(system, start, options);
  }
  StaticsResult beam = relax(system, cable.x, options);
  beam.iterations += cable.iterations;
  return beam;
}

}  // namespace

}  // namespace seacable::cable
