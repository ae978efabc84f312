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
/// interpolant is within O(dt^6) of the exact motion in position and O(dt^4) in acceleration (dt = 0.1 s:
/// ~1e-7 of the amplitude at T = 5 s); sample_interval gives the longest dt for a tolerance.
[[nodiscard]] SampledPointMotion crane_tip_series(const waves::WaveComponents& sea, const RaoTable& rao,
                                                  const ShipPlacement& placement,
                                                  const Eigen::Vector3d& offset, double dt, double duration);

/// The relative RMS error of the acceleration allowed of the interpolated series by sample_interval.
inline constexpr double crane_tip_tolerance = 1e-5;
/// sample_interval's finest interval is 1 / this [s]: the FFT of a 3-hour repeat period then has at most
/// 216 000 points a series, whatever the response's band.
inline constexpr int max_samples_per_second = 20;

/// The longest sample interval 1/q s (q a whole number with no prime factor above 5, so that the FFT of the
/// repeat period stays fast) at which the quintic Hermite interpolant of the point's motion errs in
/// acceleration by at most `tolerance` RMS, relative to the RMS of the acceleration vector. Quintic
/// Hermite interpolation (position, velocity and acceleration matched at both ends) of a harmonic of
/// frequency w at interval h errs in acceleration by 3.3176e-4 (w h)^4 RMS relative (the leading term of
/// its remainder, averaged over the interval and the phase); summed over the components of the linearised
/// point response (translation plus rotation times the offset), weighted by each one's acceleration
/// variance. The finite rotations' harmonics are small (second order in the angles) and left out; the
/// tests measure the whole error against the exact motion. Never finer than 1 / max_samples_per_second
/// (a response reaching far above the seas' usual band then errs by more than the tolerance).
[[nodiscard]] double sample_interval(const waves::WaveComponents& sea, const RaoTable& rao,
                                     const ShipPlacement& placement, const Eigen::Vector3d& offset,
                                     double tolerance = crane_tip_tolerance);

}  // namespace seacable::vessel
