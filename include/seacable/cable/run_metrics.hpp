// SPDX-License-Identifier: MIT
// The metrics of one run that a study collects: top tension statistics, extremes anywhere, slack and snap,
// payload motion.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <vector>

namespace seacable::cable {

/// One line's tension and slack after the ramp (all zero for a line the model does not have).
struct LineMetrics {
  double max_tension = 0;          ///< N: largest tension of any of its segments
  double min_tension = 0;          ///< N: smallest tension of any of its segments (<= 0: it went slack)
  double slack_time_fraction = 0;  ///< -: fraction of the time during which one of its segments was slack
  std::int64_t slack_events = 0;   ///< times it went from taut all along to slack somewhere
};

/// All in SI units; tensions are effective tensions. Taken over the record after the ramp.
struct RunMetrics {
  /// The lines with their own metrics: the model's first four (the cables of seed 004's platform).
  static constexpr int metric_lines = 4;

  double top_tension_max = 0, top_tension_min = 0, top_tension_mean = 0, top_tension_std = 0;  ///< N
  double max_tension = 0;          ///< N: largest segment tension anywhere, at any time
  double min_tension = 0;          ///< N: smallest segment tension anywhere (0 when something went slack)
  double slack_time_fraction = 0;  ///< -: fraction of the time during which some segment was slack
  std::int64_t snap_count = 0;     ///< re-tensionings of a line after slack
  double peak_snap_load = 0;       ///< N: largest tension of a line within snap_window of a re-tensioning
  double payload_max_displacement = 0;  ///< m: from its static position
  double payload_max_velocity = 0;      ///< m/s
  double payload_max_acceleration = 0;  ///< m/s^2
  /// s: mean zero-up-crossing period of the top tension about its mean, 2 pi sigma_T / sigma_dT/dt (the
  /// spectral estimate sqrt(m0/m2)); the n = duration / Tz of the Rayleigh most probable maximum.
  double top_tension_tz = 0;
  // Drum winches (0 without one), over the whole run: the drive must cope with the start-up too.
  double winch_max_drum_speed = 0;    ///< rad/s: largest drum speed, either way
  double winch_max_motor_torque = 0;  ///< N m: largest motor torque, either way
  double winch_max_power = 0;         ///< W: largest motor shaft power, driving or braking
  double winch_payout = 0;  ///< m: change of the winch line's unstretched length (< 0 hauled in); also payout
  double compensator_stroke_used = 0;          ///< m: range of the compensator's stroke after the ramp
  std::int64_t compensator_end_stop_hits = 0;  ///< contacts with either end stop after the ramp
  double payload_heave_std = 0;  ///< m: standard deviation of the payload's heave after the ramp
  double payload_heave_max = 0;  ///< m: largest heave of the payload from its static position after the ramp
  double winch_speed_rms = 0;    ///< m/s: root mean square of drum winch line speed after the ramp (effort)
  /// -: payload heave std without compensation over that with it, in the same water (with
  /// simulation.heave_reference; 0 otherwise)
  double heave_reduction_factor = 0;
  // The first free rigid body (0 without one), after the ramp, from its static pose: translations of its
  // CoG in global axes [m], changes of roll, pitch and yaw [rad].
  double body_surge_max = 0, body_sway_max = 0, body_heave_max = 0;  ///< m: largest excursion
  double body_roll_max = 0, body_pitch_max = 0, body_yaw_max = 0;    ///< rad: largest excursion
  double body_surge_std = 0, body_sway_std = 0, body_heave_std = 0;  ///< m: standard deviation
  double body_roll_std = 0, body_pitch_std = 0, body_yaw_std = 0;    ///< rad: standard deviation
  double body_max_acceleration = 0;          ///< m/s^2: largest acceleration of the CoG
  double body_max_angular_acceleration = 0;  ///< rad/s^2
  // The anchor: end A of the first line whose end A is a fixed point (0 without one), after the ramp. The
  // force the line exerts on it, as a load cell there would measure it: the end segment's tension plus the
  // half segment's wet weight that the lumping puts on the anchor node. Vertical > 0 pulls the anchor up
  // (uplift); < 0 the line leaves it downwards, onto the seabed or sagging below it.
  double anchor_horizontal_force_max = 0, anchor_horizontal_force_mean = 0;  ///< N
  double anchor_vertical_force_max = 0, anchor_vertical_force_min = 0;       ///< N
  double anchor_vertical_force_mean = 0;                                     ///< N
  /// m: the least distance of a free node (line nodes between the ends, buoys, free bodies) above the
  /// seabed, along its normal, after the ramp; < 0 where the line rests on it (the contact's penetration).
  double seabed_clearance_min = 0;
  /// The model's first metric_lines lines, in the order of [[lines]].
  std::array<LineMetrics, metric_lines> lines{};
};

/// Accumulates RunMetrics step by step, without allocating.
class MetricsRecorder {
 public:
  /// A snap load is the line's largest tension within this time after it re-tensions [s].
  static constexpr double snap_window = 1.0;

  /// `segment_line[s]` is the line of segment s; statistics start at `start_time` (the end of the ramp).
  MetricsRecorder(std::vector<int> segment_line, int lines, double start_time);

  /// After a winch end is regridded: the line of each segment anew.
  void set_segment_lines(std::vector<int> segment_line) { segment_line_ = std::move(segment_line); }

  void record(double t, double dt, const Eigen::VectorXd& tension, double top_tension,
              double payload_displacement, double payload_velocity, double payload_acceleration);
  /// The line's force on the anchor [N] and the least seabed clearance of the free nodes [m] at time t
  /// (call with the same t and dt as record(), after it).
  void record_anchor_and_seabed(double t, double dt, const Eigen::Vector3d& anchor_force,
                                double seabed_clearance);
  /// A drum winch's state after a step (whole run, not only after the ramp).
  void record_winch(double drum_speed, double motor_torque, double motor_power);
  [[nodiscard]] RunMetrics finish() const;

 private:
  std::vector<int> segment_line_;
  double start_;
  double time_ = 0, slack_time_ = 0, sum_ = 0, sum_squares_ = 0;
  std::array<double, RunMetrics::metric_lines> line_slack_time_{};
  double rate_squares_ = 0, previous_top_ = 0;  ///< of dT/dt, for top_tension_tz
  std::int64_t samples_ = 0;
  double anchor_horizontal_sum_ = 0, anchor_vertical_sum_ = 0;  ///< time integrals [N s]
  bool anchor_recorded_ = false;
  RunMetrics m_;
  std::vector<char> line_slack_;      ///< per line: slack at the previous step
  std::vector<double> snap_until_;    ///< per line: end of the open snap window, or -1
  std::vector<double> line_max_;      ///< per line: scratch, largest tension this step
  std::vector<double> line_min_;      ///< per line: scratch, smallest tension this step
  std::vector<char> line_slack_now_;  ///< per line: scratch
};

}  // namespace seacable::cable
