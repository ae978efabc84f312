// SPDX-License-Identifier: MIT
// A line between two points, and the buoys and clumps clamped on it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "seacable/model/winch.hpp"

namespace seacable::model {

/// Winch payout (positive speed) or haul-in (negative) at end B of a line: its unstretched length changes
/// as L(t) = L0 + integral of the speed from start_time, until final_length is reached.
struct Payout {
  double speed = 0.0;                                  ///< m/s: constant speed, when no history is given
  std::vector<std::array<double, 2>> speed_history{};  ///< (time s, speed m/s), piecewise linear, held after
  double start_time = 0.0;                             ///< s
  std::optional<double> final_length{};                ///< m: the winch stops when the length reaches it
  /// -: multiplies the speed and the speed history: one drum's law on lines wound at different radii (the
  /// asynchronous drums of seed 004), and a study factor.
  double speed_scale = 1.0;
};

struct Line {
  std::string name{};
  std::string line_type{};         ///< name of a LineType
  std::string end_a{};             ///< name of the Point at end A (arc length 0)
  std::string end_b{};             ///< name of the Point at end B (arc length = length)
  double length = 0.0;             ///< m: unstretched length
  std::int64_t segments = 0;       ///< number of segments (nodes = segments + 1)
  std::optional<Payout> payout{};  ///< winch at end B; none = fixed length
  std::optional<Winch> winch{};    ///< drum winch at end B, instead of a prescribed payout
  /// Name of the line whose [lines.winch] drum also spools this one at end B (empty: none): the drum turns
  /// under the sum of its lines' tensions and pays each out by its rotation (seed 004's two drums of two
  /// cables each).
  std::string drum{};
};

/// A submerged buoy (or clump weight, with volume below mass/density) clamped on a line at an arc length.
struct Buoy {
  std::string name{};
  std::string line{};       ///< name of the Line it sits on
  double arc_length = 0.0;  ///< m: unstretched arc length from end A
  double mass = 0.0;        ///< kg
  double volume = 0.0;      ///< m^3: displaced volume
  double added_mass = 0.0;  ///< kg: isotropic added mass
  double drag_area = 0.0;   ///< m^2: projected area
  double cd = 1.0;          ///< -: drag coefficient on `drag_area`
};

}  // namespace seacable::model
