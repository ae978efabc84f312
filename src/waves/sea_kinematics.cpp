// SPDX-License-Identifier: MIT
// Waves and current summed, with one elevation evaluation per point.
#include "seacable/waves/sea_kinematics.hpp"

#include <algorithm>

namespace seacable::waves {

WavesAndCurrent::WavesAndCurrent(std::shared_ptr<const AiryWaves> waves, CurrentField current)
    : waves_(std::move(waves)), current_(std::move(current)) {}

double WavesAndCurrent::elevation(double x, double y, double t) const {
  return waves_->elevation(x, y, t);
}

WaterMotion WavesAndCurrent::at(const Eigen::Vector3d& p, double t) const {
  auto [m, eta] = waves_->with_elevation(p, t);
  if (p.z() > eta) return {};
  const Eigen::Vector3d stretched(p.x(), p.y(), std::min(waves_->stretched_z(p.z(), eta), 0.0));
  m.velocity += current_.at(stretched, t).velocity;
  return m;
}

}  // namespace seacable::waves
