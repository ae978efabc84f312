// SPDX-License-Identifier: MIT
// Step halving on failure.
#include "seacable/cable/step_splitter.hpp"

#include <stdexcept>

namespace seacable::cable {

void StepSplitter::advance(Integrator& integrator, CableSystem& system, MotionState& state, double dt,
                           Loads& loads) {
  advance(integrator, system, state, dt, loads, 0);
}

void StepSplitter::advance(Integrator& integrator, CableSystem& system, MotionState& state, double dt,
                           Loads& loads, int depth) {
  MotionState& start = saved_[static_cast<std::size_t>(depth)];
  start = state;  // same-sized copies: no allocation once the sizes are set
  try {
    integrator.step(system, state, dt, loads);
  } catch (const std::runtime_error&) {
    // A failed step may have left anything in `state` (the explicit one overwrites it before it can tell):
    // the halves start again from where this step started.
    state = start;
    if (depth >= max_depth) throw;
    ++splits_;
    advance(integrator, system, state, 0.5 * dt, loads, depth + 1);
    advance(integrator, system, state, 0.5 * dt, loads, depth + 1);
  }
}

}  // namespace seacable::cable
