// SPDX-License-Identifier: MIT
// Steady current profiles over depth (uniform, power law, table), as water kinematics.
#pragma once

#include "seacable/model/environment.hpp"
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::waves {

/// The current of a model::Current in water of depth `water_depth`; steady, so its acceleration is zero.
class CurrentField final : public WaterKinematics {
 public:
  CurrentField(const model::Current& current, double water_depth);
  /// Current speed at height z (z <= 0 below the mean level; the surface speed above it) [m/s].
  [[nodiscard]] double speed(double z) const;
  [[nodiscard]] WaterMotion at(const Eigen::Vector3d& position, double t) const override;
  [[nodiscard]] double elevation(double, double, double) const override { return 0.0; }

 private:
  model::Current current_;
  double water_depth_;
  Eigen::Vector3d direction_;
};

}  // namespace seacable::waves
