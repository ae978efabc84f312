// SPDX-License-Identifier: MIT
// The motion of a point fixed on a ship from the ship's six-degree-of-freedom motion, rotations included.
#pragma once

#include <Eigen/Core>

#include "seacable/vessel/point_motion.hpp"

namespace seacable::vessel {

/// Where the ship's RAO reference point sits on average, and which way the bow points.
struct ShipPlacement {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m, global axes
  double heading = 0.0;                                ///< rad, from +x towards +y
};

/// Six DOF (surge, sway, heave [m]; roll, pitch, yaw [rad]) in ship axes, with their time derivatives.
struct SixDofState {
  Eigen::Matrix<double, 6, 1> displacement = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> velocity = Eigen::Matrix<double, 6, 1>::Zero();
  Eigen::Matrix<double, 6, 1> acceleration = Eigen::Matrix<double, 6, 1>::Zero();
};

/// Global position, velocity and acceleration of the point at `offset` (ship axes, from the reference
/// point): P = X0 + Rz(heading) (xi + R r), R = Rz(yaw) Ry(pitch) Rx(roll) as finite rotations, with the
/// velocity and acceleration the exact time derivatives of P (centripetal and cross terms included), so
/// that the three are consistent whatever the amplitude.
[[nodiscard]] PointState ship_point_state(const ShipPlacement& placement, const Eigen::Vector3d& offset,
                                          const SixDofState& motion);

}  // namespace seacable::vessel
