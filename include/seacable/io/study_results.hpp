// SPDX-License-Identifier: MIT
// The results file of a study (docs/results-format.md, Studies): the run table, written row by row as
// runs finish and serving as the study's journal; the case table and per-metric statistics, written at
// the end; the time series of selected runs; provenance.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "seacable/cable/simulation.hpp"
#include "seacable/io/hdf5/compound.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/provenance.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/run_row.hpp"
#include "seacable/study/slice.hpp"

namespace seacable::io {

/// The run table's row type: ids, status, wall time, derived metrics, then every run metric.
[[nodiscard]] hdf5::CompoundType<study::RunRow> run_row_type();

/// One row per case (design variant x sea state) of /study/cases.
struct CaseRow {
  std::int64_t case_id = 0, design = 0, sea_state = 0;
  double hs = 0, tp = 0, heading = 0, probability = 0;  ///< m, s, rad (towards), -
  std::int64_t runs = 0, runs_ok = 0, runs_failed = 0;
  double slack_probability = 0;  ///< -: share of the case's ok runs in which some segment went slack
  double snap_probability = 0;   ///< -: share of the case's ok runs with at least one snap
};
[[nodiscard]] hdf5::CompoundType<CaseRow> case_row_type();

/// The statistics of one metric in one case, across its ok realisations (/study/statistics/<metric>).
struct StatisticsRow {
  std::int64_t count = 0;
  double mean = 0, std = 0, min = 0, max = 0;
  /// Gumbel fit by maximum likelihood (metrics that are maxima only; NaN otherwise) with its most probable
  /// maximum and 90 % non-exceedance value, each with a bootstrap interval at the study's confidence.
  double gumbel_location = 0, gumbel_scale = 0;
  double mpm = 0, mpm_low = 0, mpm_high = 0;
  double p90 = 0, p90_low = 0, p90_high = 0;
};
[[nodiscard]] hdf5::CompoundType<StatisticsRow> statistics_row_type();

/// Whether a metric is a maximum over a record, whose distribution across realisations is fitted by
/// Gumbel: tensions, motions and winch loads named *max*, peak loads, and the amplification factor.
[[nodiscard]] bool is_maximum_metric(const std::string& name);

/// Counts of what is on disk.
struct StudyProgress {
  std::int64_t runs = 0, ok = 0, failed = 0;
  [[nodiscard]] std::int64_t done() const { return ok + failed; }
};

class StudyResults {
 public:
  /// Creates `output`.partial with every table at its full size (nothing but raw data changes afterwards,
  /// so a kill at any moment leaves a readable file). With a slice, only the slice's runs are pending and
  /// the file records which slice it holds (/study attributes slice_index, slice_count, slice_first,
  /// slice_end). Throws ResultsError.
  [[nodiscard]] static StudyResults create(const std::filesystem::path& output, const Provenance& provenance,
                                           const StudyInput& input, const study::Plan& plan,
                                           std::optional<study::Slice> slice = std::nullopt);
  /// Reopens the `output`.partial of an interrupted run of the same study (and the same slice). Throws
  /// ResultsError when it is missing, unreadable, belongs to another study (another input text) or holds
  /// another slice.
  [[nodiscard]] static StudyResults resume(const std::filesystem::path& output, const StudyInput& input,
                                           const study::Plan& plan,
                                           std::optional<study::Slice> slice = std::nullopt);

  /// Run ids with no row on disk yet, in order (all of them for a new file).
  [[nodiscard]] const std::vector<std::int64_t>& pending_runs() const noexcept { return pending_; }
  /// Writes a run's row (buffered: to disk at the latest after `flush_interval` s or on flush()).
  void write(const study::RunRow& row);
  void flush();
  [[nodiscard]] const StudyProgress& progress() const noexcept { return progress_; }

  /// Writes the case table and statistics from the run table, the time series of the study's selected
  /// runs (run again by `rerun`: a run is deterministic, so the series is the one of its row), then
  /// commits (renames .partial to the final name).
  void finish(const StudyInput& input, const study::Plan& plan,
              const std::function<cable::RunResult(const study::RunSpec&)>& rerun);

  /// For a slice's file: flushes, marks the slice complete (attribute slice_complete = 1; `complete` stays
  /// 0, since the study is not) and commits. The case table and statistics are left for `seacable merge`.
  void finish_slice();

  static constexpr double flush_interval = 1.0;  ///< s

 private:
  explicit StudyResults(ResultsFile file);
  void write_buffer();

  std::optional<ResultsFile> file_;
  std::vector<study::RunRow> buffer_;
  std::vector<std::int64_t> pending_;  ///< as found when created or resumed
  StudyProgress progress_;
  double last_flush_ = 0.0;
};

/// A 16-hex-digit digest of a study's input text and plan size: a .partial is resumed only by its study.
[[nodiscard]] std::string study_digest(const StudyInput& input, const study::Plan& plan);

}  // namespace seacable::io
