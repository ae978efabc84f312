// SPDX-License-Identifier: MIT
// The motion of a ship point over a whole run, synthesised once by FFT and then sampled at any time.
#pragma once

#include "seacable/vessel/rao_table.hpp"
#include "seacable/vessel/sampled_point_motion.hpp"
#include "seacable/vessel/ship_point.hpp"
#include "seacable/waves/wave_components.hpp"

namespace seacable::vessel {

/// The 6-DOF motion and its two derivatives (18 series) by inverse FFT over the sea's repeat period at
/// interval dt [s] (the repeat period must be a whole number of dt), turned into the point's position,
/// velocity and acceleration at each sample, for t in [0, duration]. Between samples the quintic Hermite
/// interpolant is within O(dt^6) of the exact motion (dt = 0.1 s: ~1e-7 of the amplitude at T = 5 s).
[[nodiscard]] SampledPointMotion crane_tip_series(const waves::WaveComponents& sea, const RaoTable& rao,
                                                  const ShipPlacement& placement,
                                                  const Eigen::Vector3d& offset, double dt, double duration);

}  // namespace seacable::vessel
