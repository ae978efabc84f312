// SPDX-License-Identifier: MIT
// The explicit scheme.
#include <Eigen/LU>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {

void SymplecticEuler::step(CableSystem& system, MotionState& state, double dt, Loads& loads) {
  system.evaluate(state.t, state.x, state.v, false, loads);
  for (int f = 0; f < system.free_count(); ++f) {
    // The lumped mass is symmetric positive definite (added mass only adds), so its inverse exists.
    state.a.col(f) = loads.mass[static_cast<std::size_t>(f)].inverse() * loads.force.col(f);
  }
  state.v += dt * state.a;
  state.x += dt * state.v;
  state.t += dt;
  if (!state.x.allFinite())
    throw DivergenceError("explicit step diverged (time step too long?)", state.t, 0.0);
}

}  // namespace seacable::cable
