// SPDX-License-Identifier: MIT
// The limiting-sea-state search: for every (design, heading, Tp) cell, bisection of Hs over the envelope's
// levels, all cells advancing together, each round one batch through study::submit. It runs no solver:
// the caller's function runs one realisation of one sea state (docs/envelope.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "seacable/envelope/decision.hpp"
#include "seacable/envelope/envelope.hpp"
#include "seacable/study/executor.hpp"

namespace seacable::envelope {

/// A criterion ready to judge: its declaration, its absolute limit per design variant, and how a run
/// row gives the value it is about (a metric, or 1/0 for whether the event happened).
struct CriterionRule {
  Criterion criterion;
  std::vector<double> limits;  ///< one per design, in the metric's unit
  std::function<double(const study::RunRow&)> value;
};

struct SearchSettings {
  Envelope envelope;
  std::int64_t designs = 1;
  std::vector<CriterionRule> rules;  ///< one per envelope.criteria, in order
  double confidence = 0.9;           ///< of every interval the decisions are taken on
  int bootstrap_resamples = 1000;
  std::int64_t seed = 1;  ///< keys the bootstrap streams (the seas are keyed by the caller's function)
  /// full_grid evaluates every Hs level of every cell: the brute-force reference the search is tested on.
  bool full_grid = false;
};

/// One sea state of a cell. The cell's index is what the seas are keyed by: `run.sea_state` is
/// heading_index x tp count + tp_index for every Hs, so a cell meets the same random seas at each Hs
/// (common random numbers), and `run.realisation` counts from 0 at every sea state.
struct SeaStateQuery {
  std::int64_t design = 0, heading_index = 0, tp_index = 0, hs_index = 0;
  double hs = 0.0, tp = 0.0, heading = 0.0;  ///< m, s, rad
};

/// Runs one realisation of a sea state; thread-safe and never throwing, like study::RunFunction.
using SeaStateRun =
    std::function<study::RunRow(const SeaStateQuery&, const study::RunSpec&, const std::atomic<bool>&)>;

/// One evaluated sea state (in order of first evaluation), with its final realisations' outcome.
struct EvaluatedSeaState {
  SeaStateQuery query;
  std::int64_t cell = 0;  ///< design x headings x tps + heading_index x tps + tp_index
  std::int64_t realisations = 0, runs_ok = 0, runs_failed = 0;
  std::int64_t first_round = 0, last_round = 0;
  Decision decision = Decision::undecided;
  std::vector<CriterionOutcome> criteria;  ///< one per rule
  std::vector<study::RunRow> runs;         ///< realisation r at index r
};

/// The limit of one cell: the last passing and first failing Hs levels (NaN: none; the limit is then
/// below hs_min, or at least hs_max), and why.
struct CellLimit {
  std::int64_t design = 0, heading_index = 0, tp_index = 0;
  double last_pass = statistics_detail::nan, first_fail = statistics_detail::nan;
  int governing = -1;      ///< criterion failing (or undecided) at first_fail; -1 when none failed
  bool undecided = false;  ///< first_fail is a sea state still undecided at realisations_max
  bool non_monotone =
      false;  ///< a lower Hs failed where a higher passed, or a statistic clearly fell with Hs
  std::int64_t evaluations = 0, runs = 0;
};

struct SearchResult {
  std::vector<EvaluatedSeaState> sea_states;
  std::vector<CellLimit> cells;  ///< design slowest, then heading, then Tp
  std::int64_t rounds = 0, runs = 0;
  bool stopped = false;  ///< options.stop_requested ended it; cells may be unfinished
};

/// Called on every rank after each round: round number, runs submitted in it, cells still open.
using RoundReport = std::function<void(std::int64_t round, std::int64_t runs, std::int64_t open_cells)>;

/// Called on every rank with each round's rows as `submit` returns them (pending ones included when a
/// stop cut the round short), before they are judged: what a journal keeps.
using RowsReport = std::function<void(std::span<const study::RunRow> rows)>;

/// Collective like study::submit: every rank calls it with the same settings and gets the same result.
[[nodiscard]] SearchResult search(const study::MpiSession& mpi, const SearchSettings& settings,
                                  const SeaStateRun& run, const study::ExecutorOptions& options = {},
                                  const RoundReport& report = {}, const RowsReport& rows_report = {});

}  // namespace seacable::envelope
