// SPDX-License-Identifier: MIT
// A point motion given by samples in time: a synthesised crane-tip record or a measured time series.
#pragma once

#include <filesystem>
#include <vector>

#include "seacable/vessel/point_motion.hpp"

namespace seacable::vessel {

/// Piecewise quintic Hermite interpolation of samples of position, velocity and acceleration: between
/// samples the motion is the one quintic matching all six values, so the returned velocity and
/// acceleration are the exact derivatives of the returned position (C2 in time). Before the first and
/// after the last sample the end state is returned (times are clamped).
class SampledPointMotion final : public PointMotion {
 public:
  /// times [s] strictly increasing, at least 2; one state per time.
  SampledPointMotion(std::vector<double> times, std::vector<PointState> states);
  [[nodiscard]] PointState at(double t) const override;
  [[nodiscard]] double start() const { return times_.front(); }
  [[nodiscard]] double end() const { return times_.back(); }

 private:
  std::vector<double> times_;
  std::vector<PointState> states_;
  bool uniform_;
};

/// From positions alone: the natural cubic spline through them gives velocity and acceleration at the
/// samples, and the quintic interpolant of those reproduces the spline exactly.
[[nodiscard]] SampledPointMotion from_positions(std::vector<double> times,
                                                const std::vector<Eigen::Vector3d>& positions);

/// Reads a prescribed motion file: `#` comments, the header `t,dx,dy,dz`, then rows of time [s] and the
/// displacement [m] of the point from `mean_position` (global axes); times strictly increasing. Throws
/// std::runtime_error naming file and line.
[[nodiscard]] SampledPointMotion read_motion_csv(const std::filesystem::path& file,
                                                 const Eigen::Vector3d& mean_position);

}  // namespace seacable::vessel
