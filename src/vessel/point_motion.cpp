// SPDX-License-Identifier: MIT
// Prescribed regular motion of a point.
#include "seacable/vessel/point_motion.hpp"

#include <cmath>
#include <numbers>

namespace seacable::vessel {

RegularPointMotion::RegularPointMotion(const Eigen::Vector3d& mean_position, const model::RegularMotion& motion)
    : mean_(mean_position), motion_(motion), omega_(2.0 * std::numbers::pi / motion.period) {}

PointState RegularPointMotion::at(double t) const {
  PointState s;
  for (int k = 0; k < 3; ++k) {
    const double phase = omega_ * t + motion_.phase[k];
    const double a = motion_.amplitude[k];
    s.position[k] = mean_[k] + a * std::sin(phase);
    s.velocity[k] = a * omega_ * std::cos(phase);
    s.acceleration[k] = -a * omega_ * omega_ * std::sin(phase);
  }
  return s;
}

}  // namespace seacable::vessel
