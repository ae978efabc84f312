// SPDX-License-Identifier: MIT
// Six-degree-of-freedom motion statistics of a body.
#include "seacable/cable/body_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace seacable::cable {

void BodyMotionRecorder::record(const RigidBodyState& s, double dt) {
  const Eigen::Vector3d offset = s.position - static_.position;
  Eigen::Vector3d turn =
      angles_from_orientation(s.orientation) - angles_from_orientation(static_.orientation);
  for (int k = 0; k < 3; ++k)  // a yaw through +-pi is a small turn, not a jump of 2 pi
    turn[k] = std::remainder(turn[k], 2.0 * std::numbers::pi);
  for (int k = 0; k < 6; ++k) {
    const double x = k < 3 ? offset[k] : turn[k - 3];
    max_[static_cast<std::size_t>(k)] = std::max(max_[static_cast<std::size_t>(k)], std::abs(x));
    sum_[static_cast<std::size_t>(k)] += x * dt;
    squares_[static_cast<std::size_t>(k)] += x * x * dt;
  }
  time_ += dt;
  // The CoG's acceleration in body axes: u' + omega x u.
  const Eigen::Vector3d a = s.acceleration.head<3>() + s.velocity.tail<3>().cross(s.velocity.head<3>());
  acceleration_ = std::max(acceleration_, a.norm());
  angular_acceleration_ = std::max(angular_acceleration_, s.acceleration.tail<3>().norm());
}

void BodyMotionRecorder::finish(RunMetrics& m) const {
  double* const maxima[6] = {&m.body_surge_max, &m.body_sway_max,  &m.body_heave_max,
                             &m.body_roll_max,  &m.body_pitch_max, &m.body_yaw_max};
  double* const deviations[6] = {&m.body_surge_std, &m.body_sway_std,  &m.body_heave_std,
                                 &m.body_roll_std,  &m.body_pitch_std, &m.body_yaw_std};
  for (std::size_t k = 0; k < 6; ++k) {
    *maxima[k] = max_[k];
    if (time_ > 0.0) {
      const double mean = sum_[k] / time_;
      *deviations[k] = std::sqrt(std::max(0.0, squares_[k] / time_ - mean * mean));
    }
  }
  m.body_max_acceleration = acceleration_;
  m.body_max_angular_acceleration = angular_acceleration_;
}

}  // namespace seacable::cable
