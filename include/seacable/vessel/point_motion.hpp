// SPDX-License-Identifier: MIT
// The one interface through which the cable model sees a prescribed point (crane tip, A-frame, fairlead):
// its position, velocity and acceleration in time, consistent with each other.
#pragma once

#include <Eigen/Core>

#include "seacable/model/point.hpp"

namespace seacable::vessel {

struct PointState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();      ///< m
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();      ///< m/s
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();  ///< m/s^2
};

/// Implementations must be const-callable from several threads.
class PointMotion {
 public:
  virtual ~PointMotion() = default;
  [[nodiscard]] virtual PointState at(double t) const = 0;
};

/// A point that stays at its initial position.
class Stationary final : public PointMotion {
 public:
  explicit Stationary(const Eigen::Vector3d& position) : position_(position) {}
  [[nodiscard]] PointState at(double) const override { return {position_, {0, 0, 0}, {0, 0, 0}}; }

 private:
  Eigen::Vector3d position_;
};

/// x_k(t) = x0_k + a_k sin(w t + phi_k), with its exact derivatives.
class RegularPointMotion final : public PointMotion {
 public:
  RegularPointMotion(const Eigen::Vector3d& mean_position, const model::RegularMotion& motion);
  [[nodiscard]] PointState at(double t) const override;

 private:
  Eigen::Vector3d mean_;
  model::RegularMotion motion_;
  double omega_;
};

}  // namespace seacable::vessel
