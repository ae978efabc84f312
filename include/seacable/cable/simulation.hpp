// SPDX-License-Identifier: MIT
// One run of one case: statics, then the time-domain simulation, with recorded series and run metrics.
#pragma once

#include <Eigen/Core>
#include <atomic>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "seacable/cable/run_metrics.hpp"
#include "seacable/cable/statics.hpp"
#include "seacable/model/model.hpp"
#include "seacable/vessel/point_motion.hpp"
#include "seacable/waves/water_kinematics.hpp"

namespace seacable::cable {

/// One row per sample, stored row-major: a sample is recorded as one contiguous row, and the matrix is
/// written to the results file as it is, without a transposing copy.
using SeriesMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// Recorded samples at the output interval.
struct TimeSeries {
  std::vector<double> time;         ///< s
  std::vector<double> top_tension;  ///< N: end B of the first line
  SeriesMatrix tension;             ///< N: samples x segments
  SeriesMatrix node_positions;      ///< m: samples x (3 nodes), x y z of node 0, then node 1, ...
  SeriesMatrix payload_position;    ///< m: samples x 3 (empty when there is no payload)
  /// m, rad: samples x 6 per rigid body of the model, in its order: x y z of the CoG, roll pitch yaw
  /// (empty without bodies)
  SeriesMatrix body_pose;
  std::vector<double> line_length;  ///< m: unstretched length of the first line with a winch (or line 0)
  // With a winch the node and segment counts change: `tension` and `node_positions` then have columns for
  // the most there will be, in line order from end A, NaN where a segment or node does not exist yet.
};

/// One recorded sample, as a SeriesSink receives it; the views are valid during the call only.
struct SeriesSample {
  double time = 0;                           ///< s
  double top_tension = 0;                    ///< N
  double line_length = 0;                    ///< m
  std::span<const double> tension;           ///< N: one per segment column (NaN where none exists yet)
  std::span<const double> node_positions;    ///< m: x y z per node column
  std::span<const double> payload_position;  ///< m: x y z, empty without a payload
  std::span<const double> body_pose;         ///< m, rad: 6 per body (TimeSeries::body_pose), or empty
};

/// Takes a run's samples as they are recorded, instead of TimeSeries holding them all: a writer streams
/// them to a file in bounded memory (a 600 s run at 0.05 s holds 20 MB of series otherwise, whose first
/// touch alone cost more than writing them).
class SeriesSink {
 public:
  virtual ~SeriesSink() = default;
  /// Called once, before the first sample: the columns every sample will have.
  virtual void begin(std::size_t segment_columns, std::size_t node_columns, bool payload,
                     std::size_t body_columns) = 0;
  virtual void sample(const SeriesSample& sample) = 0;
};

/// cancelled: stopped from outside (a study shutting down on SIGTERM); its results are not kept.
enum class RunStatus { ok, diverged, cancelled };

struct RunResult {
  RunStatus status = RunStatus::ok;
  std::string message;  ///< why a run failed; empty when ok
  StaticsResult statics;
  double static_top_tension = 0;  ///< N
  std::string integrator;
  double time_step = 0;            ///< s: the step used
  double explicit_step_limit = 0;  ///< s: the stable explicit step of the model
  std::int64_t steps = 0;
  std::int64_t substeps = 0;  ///< steps that had to be split to converge (slack and snap events)
  std::int64_t evaluations =
      0;                 ///< force evaluations of the steps (explicit: one a step; implicit: Newton's)
  double wall_time = 0;  ///< s
  double statics_wall_time = 0;  ///< s: the share of wall_time spent in statics, before the first step
  RunMetrics metrics;
  TimeSeries series;
};

struct SimulateOptions {
  double explicit_safety = 0.8;  ///< fraction of the stable explicit step used when it is automatic
  bool record_series = true;
  /// Where the samples go when not null: then `series` stays empty whatever record_series says.
  SeriesSink* series_sink = nullptr;
  /// The steady part of the water (the current) when `water` also has waves: statics sees only it, and
  /// the waves are ramped in with the excitation. Null: `water` is steady.
  const waves::WaterKinematics* steady_water = nullptr;
  /// Motions that replace those of the model's points (by point index): a vessel's crane tip.
  std::vector<std::pair<int, std::shared_ptr<const vessel::PointMotion>>> point_motions{};
  /// Checked before every step: when it becomes true the run stops with status cancelled.
  const std::atomic<bool>* cancel = nullptr;
};

/// The step an implicit run takes when none is given: set by accuracy, a fiftieth of the shortest
/// excitation period, no longer than the output interval, and dividing it.
[[nodiscard]] double automatic_implicit_step(const model::Model& model);

/// Runs the model's simulation in the given water. Never throws for a run that fails (statics or a step
/// that does not converge even when halved, a Newton matrix the solver cannot factorise, an overflow): the
/// result then has status diverged and a message, with the metrics and series up to that time. What a
/// SeriesSink throws is rethrown.
[[nodiscard]] RunResult simulate(const model::Model& model, const waves::WaterKinematics& water,
                                 const SimulateOptions& options = {});

}  // namespace seacable::cable
