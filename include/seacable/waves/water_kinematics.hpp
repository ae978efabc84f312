// SPDX-License-Identifier: MIT
// The one interface through which the cable model sees the water: velocity and acceleration of the water at
// any point and time (current plus wave particle kinematics), and the free-surface elevation.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>

namespace seacable::waves {

/// Water particle velocity and acceleration at a point [m/s, m/s^2].
struct WaterMotion {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
};

/// The water motion at a fixed number of moving points (the nodes of one run), each identified by its slot,
/// where an implementation may keep state per point between calls to evaluate the next position from the
/// last one (wave kinematics do: see AiryPointTracker). One object serves one run on one thread; the
/// results are a deterministic function of the sequence of calls.
class MovingPointKinematics {
 public:
  virtual ~MovingPointKinematics() = default;
  /// Velocity and acceleration of the water at point `slot` (< points), now at `position`, at time `t`.
  [[nodiscard]] virtual WaterMotion at(std::size_t slot, const Eigen::Vector3d& position, double t) = 0;
  /// Forgets every point's state and serves `points` points from now on (after a regridding).
  virtual void reset(std::size_t points) = 0;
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
  /// An evaluator for `points` moving points, valid while this object lives. The default has no state and
  /// calls at(); implementations that can reuse a point's previous evaluation override it.
  [[nodiscard]] virtual std::unique_ptr<MovingPointKinematics> track(std::size_t points) const;
};

/// Still water: no current, no waves.
class StillWater final : public WaterKinematics {
 public:
  [[nodiscard]] WaterMotion at(const Eigen::Vector3d&, double) const override { return {}; }
  [[nodiscard]] double elevation(double, double, double) const override { return 0.0; }
};

}  // namespace seacable::waves
