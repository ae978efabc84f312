// SPDX-License-Identifier: MIT
// Six-degree-of-freedom displacement RAOs against wave frequency and heading, interpolated.
#pragma once

#include <array>
#include <complex>
#include <filesystem>
#include <vector>

#include "seacable/model/sea.hpp"

namespace seacable::vessel {

/// Degrees of freedom in ship axes (x forward, y to port, z up, origin at the RAO reference point):
/// translations surge, sway, heave; rotations roll about x (positive: starboard down), pitch about y
/// (positive: bow down), yaw about z (positive: bow to port).
enum class Dof : int { surge = 0, sway = 1, heave = 2, roll = 3, pitch = 4, yaw = 5 };

/// Complex RAOs of the six DOF [m/m for translations, rad/m for rotations]. Phase convention (lead): a
/// wave with elevation Re{a e^(i w t)} at the reference point gives x_k(t) = Re{H_k a e^(i w t)}, so
/// x_k = |H_k| a cos(w t + arg H_k): a positive phase means the motion peaks before the crest arrives.
using Rao6 = std::array<std::complex<double>, 6>;

/// RAOs on a grid of frequencies and relative headings (direction of wave travel measured from the bow,
/// towards port: 0 following seas, 90 deg waves travelling to port (beam sea from starboard), 180 deg head
/// seas). Interpolated linearly in the real and imaginary parts over frequency and heading; the heading is
/// periodic (a single heading serves every heading); outside the frequency range the end values hold.
class RaoTable {
 public:
  /// omega [rad/s] > 0 ascending; heading [rad] in [0, 2 pi) ascending; values[h * omega.size() + w].
  RaoTable(std::vector<double> omega, std::vector<double> heading, std::vector<Rao6> values);
  [[nodiscard]] Rao6 at(double omega, double relative_heading) const;
  [[nodiscard]] const std::vector<double>& frequencies() const { return omega_; }
  [[nodiscard]] const std::vector<double>& headings() const { return heading_; }

 private:
  [[nodiscard]] Rao6 at_heading_index(std::size_t h, double omega) const;
  std::vector<double> omega_, heading_;
  std::vector<Rao6> values_;
};

/// An RAO table with every entry `rao` (e.g. heave 1, the rest 0), for tests and idealised vessels.
[[nodiscard]] RaoTable uniform_rao(const Rao6& rao);

/// Reads the CSV format of docs/waves-and-vessel.md: `#` comments, then the header
/// `omega,heading,surge_amp,surge_phase,sway_amp,sway_phase,heave_amp,heave_phase,roll_amp,roll_phase,
/// pitch_amp,pitch_phase,yaw_amp,yaw_phase`, then one row per (omega [rad/s], heading [deg]) of a full grid:
/// amplitudes in m/m and (per `conventions`) deg/m or rad/m, phases in degrees. `conventions` converts
/// phase lags, "coming from" headings and rotation units to this program's. Throws std::runtime_error
/// naming file and line.
[[nodiscard]] RaoTable read_rao_csv(const std::filesystem::path& file, model::RaoPhase phase,
                                    model::RaoHeading heading, model::RaoRotationUnit rotation_unit);

}  // namespace seacable::vessel
