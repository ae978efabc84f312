// SPDX-License-Identifier: MIT
// The sea and the ship as input values: irregular or regular waves, how they are realised, and the vessel
// whose RAOs (or a motion file) move a prescribed point.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace seacable::model {

enum class SpectrumKind { jonswap, pierson_moskowitz, torsethaugen, table };
enum class SpreadingKind { none, cos_2s, cos_n };
enum class WaveStretching { wheeler, vertical };

/// An irregular sea state. Headings are the direction the waves travel towards, from +x towards +y.
struct WaveSpectrum {
  SpectrumKind kind = SpectrumKind::jonswap;
  double hs = std::numeric_limits<double>::quiet_NaN();  ///< m: significant wave height (not for table)
  std::optional<double> tp;     ///< s: peak period; exactly one of tp, tz, t1 (tp only for torsethaugen)
  std::optional<double> tz;     ///< s: mean zero-upcrossing period
  std::optional<double> t1;     ///< s: mean centroid period
  std::optional<double> gamma;  ///< -: JONSWAP peak enhancement; none = DNV-RP-C205 rule from Hs and Tp
  std::vector<std::array<double, 2>> table{};  ///< [omega rad/s, S m^2 s/rad] for kind = table
  double heading = 0.0;                        ///< rad: mean direction of travel
  SpreadingKind spreading = SpreadingKind::none;
  double spreading_exponent = 2.0;  ///< -: s of cos-2s or n of cos^n
};

/// A single harmonic wave, for RAO sweeps and comparisons with frequency-domain results.
struct RegularWave {
  double height = std::numeric_limits<double>::quiet_NaN();  ///< m: crest to trough
  double period = std::numeric_limits<double>::quiet_NaN();  ///< s
  double heading = 0.0;                                      ///< rad: direction of travel
  double phase = 0.0;                                        ///< rad: of the elevation at the origin at t = 0
};

/// How an irregular sea is cut into components and which realisation a single run uses.
struct WaveRealisation {
  std::int64_t components = 200;     ///< -: number of wave components
  std::optional<double> omega_min;   ///< rad/s: none = automatic energy band
  std::optional<double> omega_max;   ///< rad/s
  bool rayleigh_amplitudes = false;  ///< random amplitudes as well as phases
  std::int64_t seed = 1;             ///< study seed (a study overrides it)
  std::int64_t realisation = 0;      ///< realisation index for a single run (a study sets it per run)
  bool decorrelate_designs = false;  ///< each design variant draws its own seas (off: common random numbers)
};

/// The waves of a model: at most one of spectrum and regular_wave; neither means still water.
struct Sea {
  std::optional<WaveSpectrum> spectrum{};
  std::optional<RegularWave> regular_wave{};
  WaveRealisation realisation{};
  WaveStretching stretching = WaveStretching::wheeler;
  bool infinite_depth = false;  ///< deep-water kinematics whatever the water depth
  /// -: relative RMS error allowed in the water acceleration at moving nodes from sampling the kinematics
  /// in time and interpolating (waves::SamplingPlan); 0 evaluates every node at every step.
  double kinematics_tolerance = 1e-3;
  /// The smallest kinematics_tolerance other than 0: the samples are kept in single precision.
  static constexpr double min_kinematics_tolerance = 1e-5;
};

enum class RaoPhase { lead, lag };        ///< x = A cos(w t + p) (lead) or A cos(w t - p) (lag)
enum class RaoHeading { towards, from };  ///< wave heading in the file: direction of travel or of origin
enum class RaoRotationUnit { degrees, radians };  ///< rotation amplitudes in the file per metre of wave

/// A vessel that drives one prescribed point of the model: by displacement RAOs in the sea of [sea], or
/// by a time series of the point's displacement.
struct Vessel {
  std::string point{};        ///< name of the prescribed point it moves (crane tip, A-frame, fairlead)
  std::string rao_file{};     ///< CSV of 6-DOF displacement RAOs (docs/waves-and-vessel.md); or
  std::string motion_file{};  ///< CSV time series t, dx, dy, dz of the point's displacement
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< m: RAO reference point, global axes
  double heading = 0.0;                                ///< rad: bow direction, from +x towards +y
  /// m: the point relative to the RAO reference point in ship axes (x forward, y to port, z up).
  Eigen::Vector3d point_offset = Eigen::Vector3d::Zero();
  RaoPhase rao_phase = RaoPhase::lead;
  RaoHeading rao_heading = RaoHeading::towards;
  RaoRotationUnit rao_rotation_unit = RaoRotationUnit::degrees;
};

}  // namespace seacable::model
