// SPDX-License-Identifier: MIT
// Pseudo-transient Newton solution of the static equilibrium.
#include "seacable/cable/statics.hpp"

#include <algorithm>
#include <cmath>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {

StaticsResult solve_statics(CableSystem& system, const StaticsOptions& options) {
  const int n = system.free_count();
  StaticsResult result;
  result.x = system.initial_positions();
  Loads loads = system.make_loads();
  BlockSolver solver(n, system.edges());
  BlockSystem matrix;
  matrix.resize(n, system.edges());
  const Eigen::Matrix3Xd still = Eigen::Matrix3Xd::Zero(3, n);
  // The equilibrium is that of the mean environment: current, no waves.
  struct StaticScope {
    CableSystem& s;
    explicit StaticScope(CableSystem& system) : s(system) { s.set_static(true); }
    ~StaticScope() { s.set_static(false); }
  } scope(system);

  // Force scale: the heaviest node's weight, so that the tolerance means the same for a wire and a chain.
  system.evaluate(0.0, result.x, still, false, loads);
  double scale = 0.0;
  for (const auto& m : loads.mass)
    scale = std::max(scale, m.trace() / 3.0);
  scale *= system.discretisation().gravity;

  double h = 1.0;  // s: pseudo time step
  double previous = -1.0;
  Eigen::Matrix3Xd dx(3, n);
  for (int it = 1; it <= options.max_iterations; ++it) {
    system.evaluate(0.0, result.x, still, true, loads);
    const double residual = loads.force.cwiseAbs().maxCoeff();
    // Switched evolution relaxation: h^2 grows as the residual falls, bounded so the term never vanishes.
    if (previous > 0.0) h = std::clamp(h * std::sqrt(previous / std::max(residual, 1e-300)), 1e-3, 1e4);
    previous = residual;
    for (int f = 0; f < n; ++f)
      matrix.diagonal[static_cast<std::size_t>(f)] = loads.stiffness.diagonal[static_cast<std::size_t>(f)] +
                                                     loads.mass[static_cast<std::size_t>(f)] / (h * h);
    matrix.coupling = loads.stiffness.coupling;
    dx = loads.force;
    solver.solve(matrix, dx);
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

}  // namespace seacable::cable
