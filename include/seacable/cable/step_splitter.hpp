// SPDX-License-Identifier: MIT
// Advancing by one step, halving it where the integrator fails.
#pragma once

#include <cstdint>
#include <vector>

#include "seacable/cable/integrator.hpp"

namespace seacable::cable {

/// Advances by dt and, where a step fails (Newton does not converge, the block solve meets a matrix it
/// cannot factorise, the state stops being finite), restores the state at the start of that step and takes
/// it as two halves, recursively down to dt / 2^max_depth, before giving up: Newton can stall at the kink
/// of a tension-only segment going slack or snapping taut, and an indefinite tangent (compression,
/// snap-through) can pass at a shorter step. The run then goes on at the normal step. Owns one saved state
/// per depth, so a step allocates nothing (except after a regrid changes the number of nodes).
class StepSplitter {
 public:
  static constexpr int max_depth = 8;

  /// Advances `state` by dt; rethrows the last failure (a std::runtime_error) when even dt / 2^max_depth
  /// fails, with `state` then restored to the start of the failed sub-step.
  void advance(Integrator& integrator, CableSystem& system, MotionState& state, double dt, Loads& loads);

  /// Steps split so far (one per failed attempt).
  [[nodiscard]] std::int64_t splits() const noexcept { return splits_; }

 private:
  void advance(Integrator& integrator, CableSystem& system, MotionState& state, double dt, Loads& loads,
               int depth);

  std::vector<MotionState> saved_ = std::vector<MotionState>(max_depth + 1);
  std::int64_t splits_ = 0;
};

}  // namespace seacable::cable
