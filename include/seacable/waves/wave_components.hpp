// SPDX-License-Identifier: MIT
// A realised sea: the list of regular wave components whose sum is the free surface.
#pragma once

#include <vector>

namespace seacable::waves {

/// One linear wave: elevation a cos(omega t - k (x cos(b) + y sin(b)) + phase).
struct WaveComponent {
  double omega = 0.0;      ///< rad/s
  double k = 0.0;          ///< rad/m, from the dispersion relation at the sea's depth
  double amplitude = 0.0;  ///< m
  double phase = 0.0;      ///< rad: phase of the elevation at the origin at t = 0
  double heading = 0.0;    ///< rad: direction of travel, from +x towards +y
};

/// The components of one realisation, with the depth they were built for. Every omega is a whole multiple
/// of 2 pi / repeat_period, so the record repeats after exactly repeat_period (chosen >= the duration it
/// is for) and can be synthesised by one FFT over that period.
struct WaveComponents {
  std::vector<WaveComponent> components;
  double repeat_period = 0.0;  ///< s
  double depth = 0.0;          ///< m, or +infinity for deep water
  double gravity = 9.80665;    ///< m/s^2

  /// The variance of the elevation, sum of a^2 / 2 [m^2].
  [[nodiscard]] double variance() const;
};

/// A single regular wave of height `height` [m] (crest to trough), period [s], heading [rad] (direction of
/// travel) and phase [rad] (the crest passes the origin at t = -phase / omega); repeat_period = period.
[[nodiscard]] WaveComponents regular_wave(double height, double period, double heading, double phase,
                                          double depth, double gravity);

}  // namespace seacable::waves
