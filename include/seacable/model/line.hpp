// SPDX-License-Identifier: MIT
// A line between two points, and the buoys and clumps clamped on it.
#pragma once

#include <cstdint>
#include <string>

namespace seacable::model {

struct Line {
  std::string name{};
  std::string line_type{};    ///< name of a LineType
  std::string end_a{};        ///< name of the Point at end A (arc length 0)
  std::string end_b{};        ///< name of the Point at end B (arc length = length)
  double length = 0.0;        ///< m: unstretched length
  std::int64_t segments = 0;  ///< number of segments (nodes = segments + 1)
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
