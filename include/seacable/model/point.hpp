// SPDX-License-Identifier: MIT
// Line ends and joints: anchors, vessel connection points and free lumped bodies.
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>

namespace seacable::model {

enum class PointKind {
  fixed,       ///< does not move: an anchor or a fixed structure
  prescribed,  ///< moves as prescribed: a crane tip, A-frame or fairlead
  free,        ///< a lumped body moved by its loads: payload, ROV, clump weight
};

/// A regular harmonic motion about the initial position, per axis (before the vessel model exists, and
/// later for RAO sweeps): x_k(t) = amplitude_k sin(2 pi t / period + phase_k).
struct RegularMotion {
  Eigen::Vector3d amplitude = Eigen::Vector3d::Zero();  ///< m
  double period = 10.0;                                 ///< s
  Eigen::Vector3d phase = Eigen::Vector3d::Zero();      ///< rad
};

struct Point {
  std::string name{};
  PointKind kind = PointKind::fixed;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m: initial position
  // Lumped-body properties, for free points only.
  double mass = 0.0;                                     ///< kg
  double volume = 0.0;                                   ///< m^3: displaced volume
  Eigen::Vector3d added_mass = Eigen::Vector3d::Zero();  ///< kg, per global axis
  Eigen::Vector3d drag_area = Eigen::Vector3d::Zero();   ///< m^2: projected area per axis
  Eigen::Vector3d cd = Eigen::Vector3d::Ones();          ///< -: drag coefficient per axis
  std::optional<RegularMotion> motion{};                 ///< for prescribed points; none = stays put
};

}  // namespace seacable::model
