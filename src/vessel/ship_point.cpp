// SPDX-License-Identifier: MIT
// Rigid-body kinematics of a ship point: rotation matrices and their first and second time derivatives.
#include "seacable/vessel/ship_point.hpp"

#include <Eigen/Dense>
#include <cmath>

namespace seacable::vessel {
namespace {

/// R(a), dR/da and d2R/da2 for a rotation by angle a about one axis.
struct AxisRotation {
  Eigen::Matrix3d r, d1, d2;
};

AxisRotation about(int axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  AxisRotation m{Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero(), Eigen::Matrix3d::Zero()};
  const int i = (axis + 1) % 3, j = (axis + 2) % 3;  // the plane the rotation turns: y-z, z-x or x-y
  m.r(axis, axis) = 1.0;
  m.r(i, i) = c, m.r(i, j) = -s, m.r(j, i) = s, m.r(j, j) = c;
  m.d1(i, i) = -s, m.d1(i, j) = -c, m.d1(j, i) = c, m.d1(j, j) = -s;
  m.d2(i, i) = -c, m.d2(i, j) = s, m.d2(j, i) = -s, m.d2(j, j) = -c;
  return m;
}

/// A rotation angle's matrix and its time derivatives, given the angle's rate and acceleration.
struct Timed {
  Eigen::Matrix3d r, dr, ddr;
};

Timed timed(int axis, double angle, double rate, double acceleration) {
  const auto m = about(axis, angle);
  return {m.r, m.d1 * rate, m.d2 * rate * rate + m.d1 * acceleration};
}

}  // namespace

PointState ship_point_state(const ShipPlacement& placement, const Eigen::Vector3d& offset,
                            const SixDofState& x) {
  const auto a = timed(2, x.displacement[5], x.velocity[5], x.acceleration[5]);  // yaw
  const auto b = timed(1, x.displacement[4], x.velocity[4], x.acceleration[4]);  // pitch
  const auto c = timed(0, x.displacement[3], x.velocity[3], x.acceleration[3]);  // roll
  const Eigen::Matrix3d r = a.r * b.r * c.r;
  const Eigen::Matrix3d dr = a.dr * b.r * c.r + a.r * b.dr * c.r + a.r * b.r * c.dr;
  const Eigen::Matrix3d ddr = a.ddr * b.r * c.r + a.r * b.ddr * c.r + a.r * b.r * c.ddr +
                              2.0 * (a.dr * b.dr * c.r + a.dr * b.r * c.dr + a.r * b.dr * c.dr);
  const Eigen::Matrix3d to_global = about(2, placement.heading).r;
  PointState s;
  s.position = placement.position + to_global * (x.displacement.head<3>() + r * offset);
  s.velocity = to_global * (x.velocity.head<3>() + dr * offset);
  s.acceleration = to_global * (x.acceleration.head<3>() + ddr * offset);
  return s;
}

}  // namespace seacable::vessel
