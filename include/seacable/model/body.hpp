// SPDX-License-Identifier: MIT
// Rigid bodies in six degrees of freedom: a platform hung on cables, a subsea unit on a sling, an ROV.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "seacable/model/point.hpp"

namespace seacable::model {

enum class BodyKind {
  fixed,       ///< does not move
  prescribed,  ///< its origin follows `motion` (orientation held), like a prescribed point
  free,        ///< moved by its loads: Newton-Euler in six degrees of freedom
};

/// A point fixed in the body that a line end attaches to, written `end_b = "body.connection"`.
struct Connection {
  std::string name{};
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m: in body axes, from the body origin
};

/// A rigid body. Orientation: roll phi about x, pitch theta about y, yaw psi about z, applied as
/// R = Rz(psi) Ry(theta) Rx(phi) (body to global; the z-y-x sequence of ship and aircraft motions).
/// Body-axis quantities are measured from the body origin (`position`) unless said otherwise.
struct Body {
  std::string name{};
  BodyKind kind = BodyKind::free;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();           ///< m: global position of the body origin
  Eigen::Vector3d orientation = Eigen::Vector3d::Zero();        ///< rad: roll, pitch, yaw
  double mass = 0.0;                                            ///< kg
  Eigen::Vector3d centre_of_gravity = Eigen::Vector3d::Zero();  ///< m: body axes
  /// kg m^2: about the centre of gravity in body axes; 3 values (diagonal) or 9 (row by row, symmetric).
  std::vector<double> inertia{};
  double volume = 0.0;                                  ///< m^3: displaced volume
  std::optional<Eigen::Vector3d> centre_of_buoyancy{};  ///< m: body axes; none = the CoG
  /// kg, kg m, kg m^2: added mass about the CoG in body axes (surge, sway, heave, roll, pitch, yaw):
  /// 6 values (diagonal) or 36 (row by row, symmetric); applies while the centre of buoyancy is submerged.
  std::vector<double> added_mass{};
  std::vector<double> linear_damping{};  ///< N s/m, N m s: 6 per body axis, on the velocity through the water
  std::vector<double> quadratic_damping{};              ///< N s^2/m^2, N m s^2: 6 per body axis, on |v| v
  Eigen::Vector3d drag_area = Eigen::Vector3d::Zero();  ///< m^2: projected area normal to each body axis
  Eigen::Vector3d cd = Eigen::Vector3d::Ones();         ///< -: drag coefficient per body axis
  std::vector<Connection> connections{};
  std::optional<RegularMotion> motion{};  ///< prescribed bodies: motion of the origin; none = stays put
};

}  // namespace seacable::model
