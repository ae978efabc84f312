// SPDX-License-Identifier: MIT
// Step-by-step accumulation of run metrics.
#include "seacable/cable/run_metrics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace seacable::cable {

MetricsRecorder::MetricsRecorder(std::vector<int> segment_line, int lines, double start_time)
    : segment_line_(std::move(segment_line)),
      start_(start_time),
      line_slack_(static_cast<std::size_t>(lines), 0),
      snap_until_(static_cast<std::size_t>(lines), -1.0),
      line_max_(static_cast<std::size_t>(lines), 0.0),
      line_min_(static_cast<std::size_t>(lines), 0.0),
      line_slack_now_(static_cast<std::size_t>(lines), 0) {
  m_.top_tension_min = m_.min_tension = std::numeric_limits<double>::infinity();
  for (int l = 0; l < std::min(lines, RunMetrics::metric_lines); ++l)
    m_.lines[static_cast<std::size_t>(l)].min_tension = std::numeric_limits<double>::infinity();
}

void MetricsRecorder::record(double t, double dt, const Eigen::VectorXd& tension, double top_tension,
                             double payload_displacement, double payload_velocity,
                             double payload_acceleration) {
  if (t < start_) return;
  std::fill(line_max_.begin(), line_max_.end(), 0.0);
  std::fill(line_min_.begin(), line_min_.end(), std::numeric_limits<double>::infinity());
  std::fill(line_slack_now_.begin(), line_slack_now_.end(), 0);
  bool any_slack = false;
  for (Eigen::Index s = 0; s < tension.size(); ++s) {
    const double value = tension[s];
    const auto line = static_cast<std::size_t>(segment_line_[static_cast<std::size_t>(s)]);
    line_max_[line] = std::max(line_max_[line], value);
    line_min_[line] = std::min(line_min_[line], value);
    if (value <= 0.0) line_slack_now_[line] = 1, any_slack = true;
    m_.max_tension = std::max(m_.max_tension, value);
    m_.min_tension = std::min(m_.min_tension, value);
  }
  if (any_slack) slack_time_ += dt;
  time_ += dt;
  for (std::size_t l = 0; l < line_max_.size(); ++l) {
    // A snap is the step at which a line that had a slack segment is taut all along again.
    if (line_slack_[l] && !line_slack_now_[l]) {
      ++m_.snap_count;
      snap_until_[l] = t + snap_window;
    }
    if (snap_until_[l] >= t) m_.peak_snap_load = std::max(m_.peak_snap_load, line_max_[l]);
    if (line_slack_now_[l]) snap_until_[l] = -1.0;
    if (l < m_.lines.size()) {
      LineMetrics& lm = m_.lines[l];
      lm.max_tension = std::max(lm.max_tension, line_max_[l]);
      lm.min_tension = std::min(lm.min_tension, line_min_[l]);
      if (line_slack_now_[l]) {
        line_slack_time_[l] += dt;
        if (!line_slack_[l]) ++lm.slack_events;
      }
    }
    line_slack_[l] = line_slack_now_[l];
  }
  m_.top_tension_max = std::max(m_.top_tension_max, top_tension);
  m_.top_tension_min = std::min(m_.top_tension_min, top_tension);
  if (samples_ > 0 && dt > 0.0) {
    const double rate = (top_tension - previous_top_) / dt;
    rate_squares_ += rate * rate * dt;
  }
  previous_top_ = top_tension;
  sum_ += top_tension * dt;
  sum_squares_ += top_tension * top_tension * dt;
  ++samples_;
  m_.payload_max_displacement = std::max(m_.payload_max_displacement, payload_displacement);
  m_.payload_max_velocity = std::max(m_.payload_max_velocity, payload_velocity);
  m_.payload_max_acceleration = std::max(m_.payload_max_acceleration, payload_acceleration);
}

void MetricsRecorder::record_anchor_and_seabed(double t, double dt, const Eigen::Vector3d& anchor_force,
                                               double seabed_clearance) {
  if (t < start_) return;
  const double horizontal = anchor_force.head<2>().norm(), vertical = anchor_force.z();
  if (!anchor_recorded_) {
    m_.anchor_vertical_force_max = -std::numeric_limits<double>::infinity();
    m_.anchor_vertical_force_min = m_.seabed_clearance_min = std::numeric_limits<double>::infinity();
    anchor_recorded_ = true;
  }
  m_.anchor_horizontal_force_max = std::max(m_.anchor_horizontal_force_max, horizontal);
  m_.anchor_vertical_force_max = std::max(m_.anchor_vertical_force_max, vertical);
  m_.anchor_vertical_force_min = std::min(m_.anchor_vertical_force_min, vertical);
  anchor_horizontal_sum_ += horizontal * dt;
  anchor_vertical_sum_ += vertical * dt;
  m_.seabed_clearance_min = std::min(m_.seabed_clearance_min, seabed_clearance);
}

void MetricsRecorder::record_winch(double drum_speed, double motor_torque, double motor_power) {
  m_.winch_max_drum_speed = std::max(m_.winch_max_drum_speed, std::abs(drum_speed));
  m_.winch_max_motor_torque = std::max(m_.winch_max_motor_torque, std::abs(motor_torque));
  m_.winch_max_power = std::max(m_.winch_max_power, std::abs(motor_power));
}

RunMetrics MetricsRecorder::finish() const {
  RunMetrics m = m_;
  if (samples_ == 0 || time_ <= 0.0) return RunMetrics{};
  m.top_tension_mean = sum_ / time_;  // time-weighted, so that a variable step does not bias it
  m.top_tension_std =
      std::sqrt(std::max(0.0, sum_squares_ / time_ - m.top_tension_mean * m.top_tension_mean));
  m.slack_time_fraction = slack_time_ / time_;
  for (std::size_t l = 0; l < m.lines.size(); ++l)
    m.lines[l].slack_time_fraction = line_slack_time_[l] / time_;
  const double rate_std = std::sqrt(rate_squares_ / time_);
  m.top_tension_tz = rate_std > 0.0 ? 2.0 * std::numbers::pi * m.top_tension_std / rate_std : 0.0;
  m.anchor_horizontal_force_mean = anchor_horizontal_sum_ / time_;
  m.anchor_vertical_force_mean = anchor_vertical_sum_ / time_;
  if (!anchor_recorded_)
    m.anchor_vertical_force_max = m.anchor_vertical_force_min = m.seabed_clearance_min = 0;
  if (!std::isfinite(m.seabed_clearance_min)) m.seabed_clearance_min = 0;  // no free node to measure
  return m;
}

}  // namespace seacable::cable
