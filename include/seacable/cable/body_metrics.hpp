// SPDX-License-Identifier: MIT
// The motion metrics of a run's first free rigid body: six degrees of freedom from its static pose.
#pragma once

#include <array>

#include "seacable/cable/rigid_body.hpp"
#include "seacable/cable/run_metrics.hpp"

namespace seacable::cable {

/// Accumulates the largest excursion and the standard deviation of surge, sway, heave (CoG, global) and
/// roll, pitch, yaw (their change from the static ones), and the largest accelerations; allocates nothing.
class BodyMotionRecorder {
 public:
  explicit BodyMotionRecorder(const RigidBodyState& statics) : static_(statics) {}
  void record(const RigidBodyState& s, double dt);
  /// Writes the body_* metrics.
  void finish(RunMetrics& m) const;

 private:
  RigidBodyState static_;
  std::array<double, 6> max_{}, sum_{}, squares_{};
  double time_ = 0.0, acceleration_ = 0.0, angular_acceleration_ = 0.0;
};

}  // namespace seacable::cable
