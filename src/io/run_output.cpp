// SPDX-License-Identifier: MIT
// Layout of a run in the results file.
#include "seacable/io/run_output.hpp"

#include <string>
#include <vector>

namespace seacable::io {
namespace {

/// Writes straight from the matrix's memory: it is row-major, as the file is (a column-major matrix passed
/// here is converted once, which only the small statics table does).
void write_matrix(hdf5::Group& g, const char* name, const cable::SeriesMatrix& rows, const char* units) {
  auto d = g.write_dataset(name, std::span<const double>(rows.data(), static_cast<std::size_t>(rows.size())),
                           {static_cast<std::size_t>(rows.rows()), static_cast<std::size_t>(rows.cols())});
  d.set_attribute("units", units);
}

void write_vector(hdf5::Group& g, const char* name, std::span<const double> v, const char* units) {
  g.write_dataset(name, v).set_attribute("units", units);
}

hdf5::CompoundType<cable::LineMetrics> line_metrics_type() {
  using L = cable::LineMetrics;
  return hdf5::CompoundType<L>{}
      .add("max_tension", &L::max_tension, "N")
      .add("min_tension", &L::min_tension, "N")
      .add("slack_time_fraction", &L::slack_time_fraction, "1")
      .add("slack_events", &L::slack_events, "");
}

}  // namespace

hdf5::CompoundType<cable::RunMetrics> run_metrics_type() {
  using M = cable::RunMetrics;
  return hdf5::CompoundType<M>{}
      .add("top_tension_max", &M::top_tension_max, "N")
      .add("top_tension_min", &M::top_tension_min, "N")
      .add("top_tension_mean", &M::top_tension_mean, "N")
      .add("top_tension_std", &M::top_tension_std, "N")
      .add("max_tension", &M::max_tension, "N")
      .add("min_tension", &M::min_tension, "N")
      .add("slack_time_fraction", &M::slack_time_fraction, "1")
      .add("snap_count", &M::snap_count, "")
      .add("peak_snap_load", &M::peak_snap_load, "N")
      .add("payload_max_displacement", &M::payload_max_displacement, "m")
      .add("payload_max_velocity", &M::payload_max_velocity, "m/s")
      .add("payload_max_acceleration", &M::payload_max_acceleration, "m/s^2")
      .add("top_tension_tz", &M::top_tension_tz, "s")
      .add("winch_max_drum_speed", &M::winch_max_drum_speed, "rad/s")
      .add("winch_max_motor_torque", &M::winch_max_motor_torque, "N m")
      .add("winch_max_power", &M::winch_max_power, "W")
      .add("winch_payout", &M::winch_payout, "m")
      .add("compensator_stroke_used", &M::compensator_stroke_used, "m")
      .add("compensator_end_stop_hits", &M::compensator_end_stop_hits, "")
      .add("payload_heave_std", &M::payload_heave_std, "m")
      .add("payload_heave_max", &M::payload_heave_max, "m")
      .add("winch_speed_rms", &M::winch_speed_rms, "m/s")
      .add("heave_reduction_factor", &M::heave_reduction_factor, "1")
      .add("body_surge_max", &M::body_surge_max, "m")
      .add("body_sway_max", &M::body_sway_max, "m")
      .add("body_heave_max", &M::body_heave_max, "m")
      .add("body_roll_max", &M::body_roll_max, "rad")
      .add("body_pitch_max", &M::body_pitch_max, "rad")
      .add("body_yaw_max", &M::body_yaw_max, "rad")
      .add("body_surge_std", &M::body_surge_std, "m")
      .add("body_sway_std", &M::body_sway_std, "m")
      .add("body_heave_std", &M::body_heave_std, "m")
      .add("body_roll_std", &M::body_roll_std, "rad")
      .add("body_pitch_std", &M::body_pitch_std, "rad")
      .add("body_yaw_std", &M::body_yaw_std, "rad")
      .add("body_max_acceleration", &M::body_max_acceleration, "m/s^2")
      .add("body_max_angular_acceleration", &M::body_max_angular_acceleration, "rad/s^2")
      .add("anchor_horizontal_force_max", &M::anchor_horizontal_force_max, "N")
      .add("anchor_horizontal_force_mean", &M::anchor_horizontal_force_mean, "N")
      .add("anchor_vertical_force_max", &M::anchor_vertical_force_max, "N")
      .add("anchor_vertical_force_min", &M::anchor_vertical_force_min, "N")
      .add("anchor_vertical_force_mean", &M::anchor_vertical_force_mean, "N")
      .add("seabed_clearance_min", &M::seabed_clearance_min, "m")

      .embed_each(&M::lines, line_metrics_type(), "line_");
}

void write_run(hdf5::Group& group, const model::Model& model, const cable::RunResult& run) {
  group.set_attribute("status", run.status == cable::RunStatus::ok          ? "ok"
                                : run.status == cable::RunStatus::cancelled ? "cancelled"
                                                                            : "diverged");
  group.set_attribute("message", run.message);
  group.set_attribute("integrator", run.integrator);
  group.set_attribute("time_step", run.time_step);
  group.set_attribute("explicit_step_limit", run.explicit_step_limit);
  group.set_attribute("steps", run.steps);
  group.set_attribute("split_steps", run.substeps);
  group.set_attribute("wall_time", run.wall_time);

  auto statics = group.create_group("statics");
  statics.set_attribute("iterations", static_cast<std::int64_t>(run.statics.iterations));
  statics.set_attribute("residual", run.statics.residual);
  statics.set_attribute("top_tension", run.static_top_tension);
  const std::vector<double> tension(run.statics.tension.data(),
                                    run.statics.tension.data() + run.statics.tension.size());
  write_vector(statics, "tension", tension, "N");
  write_matrix(statics, "free_node_positions", run.statics.x.transpose(), "m");

  const cable::RunMetrics metrics = run.metrics;
  group.write_table("metrics", run_metrics_type(), std::span<const cable::RunMetrics>(&metrics, 1));

  const auto& s = run.series;
  if (s.time.empty()) return;
  auto series = group.create_group("time_series");
  series.set_attribute("output_interval", model.simulation.output_interval);
  write_vector(series, "time", s.time, "s");
  write_vector(series, "top_tension", s.top_tension, "N");
  if (!s.line_length.empty()) write_vector(series, "line_length", s.line_length, "m");
  write_matrix(series, "tension", s.tension, "N");
  write_matrix(series, "node_positions", s.node_positions, "m");
  if (s.payload_position.size() > 0) write_matrix(series, "payload_position", s.payload_position, "m");
  if (s.body_pose.size() > 0) write_matrix(series, "body_pose", s.body_pose, "m, rad");
}

}  // namespace seacable::io
