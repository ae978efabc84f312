// SPDX-License-Identifier: MIT
// The one interface through which the cable model sees the water: velocity and acceleration of the water at
// any point and time (current plus wave particle kinematics), and the free-surface elevation.
#pragma once

#include <Eigen/Core>

namespace seacable::waves {

/// Water particle velocity and acceleration at a point [m/s, m/s^2].
struct WaterMotion {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// Implementations must be safe to call concurrently from several threads (const, no hidden state), since
/// one sea serves every thread's runs. Coordinates: z up, origin at the mean free surface.
class WaterKinematics {
 public:
  virtual ~WaterKinematics() = default;
  /// Velocity and acceleration of the water at `position` and time `t`; zero above the free surface.
  [[nodiscard]] virtual WaterMotion at(const Eigen::Vector3d& position, double t) const = 0;
  /// Free-surface elevation above the mean level at horizontal position (x, y) and time `t` [m].
  [[nodiscard]] virtual double elevation(double x, double y, double t) const = 0;
};

/// Still water: no current, no waves.
class StillWater final : public WaterKinematics {
 public:
  [[nodiscard]] WaterMotion at(const Eigen::Vector3d&, double) const override { return {}; }
  [[nodiscard]] double elevation(double, double, double) const override { return 0.0; }
};

}  // namespace seacable::waves
