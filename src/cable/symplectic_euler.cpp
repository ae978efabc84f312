// SPDX-License-Identifier: MIT
// The explicit scheme.
#include <Eigen/LU>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {

// Damping (axial, drag, seabed) enters through F(x, v) at the velocity of the start of the step: its
// stable step is 2 (sqrt(1 + zeta^2) - zeta) / omega_max, not 2 / omega_max (derivation at
// damped_explicit_step_limit, line_properties.cpp).
void SymplecticEuler::step(CableSystem& system, MotionState& state, double dt, Loads& loads) {
  if (!state.bodies.empty()) system.set_bodies(state.bodies);
  system.evaluate(state.t, state.x, state.v, false, loads);
  ++evaluations_;
  for (int f = 0; f < system.free_count(); ++f) {
    // The lumped mass is symmetric positive definite (added mass only adds), so its inverse exists.
    state.a.col(f) = loads.mass[static_cast<std::size_t>(f)].inverse() * loads.force.col(f);
  }
  state.v += dt * state.a;
  state.x += dt * state.v;
  state.t += dt;
  const auto& bodies = system.bodies();
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (!bodies[b].is_free()) continue;
    RigidBodyState& body = state.bodies[b];
    advance_body(body, bodies[b].acceleration(body, loads.body_load[b]), dt);
    if (!body.position.allFinite() || !body.velocity.allFinite())
      throw DivergenceError("explicit step diverged on a rigid body (time step too long?)", state.t, 0.0);
  }
  if (!state.bodies.empty()) system.set_bodies(state.bodies);  // for the end-of-step tensions
  // The first sign of an unstable step (an axial mode beyond the step's limit doubling in sign-flips) is
  // an overflow: what it overwrote is restored by the caller (StepSplitter) before a retry.
  if (!state.x.allFinite() || !state.v.allFinite())
    throw DivergenceError("explicit step diverged (time step too long?)", state.t, 0.0);
}

}  // namespace seacable::cable
