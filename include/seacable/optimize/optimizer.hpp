// SPDX-License-Identifier: MIT
// Multi-start NLopt over a problem's variables, every evaluation one batch through study::submit: all the
// sea states x realisations of a design, and of every start waiting for one, go out together. It runs no
// solver: the caller's function runs one realisation of one sea state of a design (docs/optimization.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "seacable/optimize/problem.hpp"
#include "seacable/study/executor.hpp"

namespace seacable::optimize {

/// A figure of the runs (a metric, or 1/0 for whether an event happened), like envelope::CriterionRule.
using RowValue = std::function<double(const study::RunRow&)>;

struct Settings {
  Problem problem;
  /// Outer cases, each optimised on its own: the problem's cases (or one) x the study's design variants,
  /// the case slowest.
  std::int64_t designs = 1;
  /// Per design: which variables it optimises (the others stay at their start values); empty: all of them.
  std::vector<std::vector<char>> active_variables{};
  /// Per sea state: its probability (the weights of Aggregate::weighted).
  std::vector<double> sea_state_weights{1.0};
  std::int64_t realisations = 1;  ///< per sea state and evaluation: the fitted set
  double confidence = 0.9;
  int bootstrap_resamples = 1000;
  std::int64_t seed = 1;                    ///< keys the bootstrap streams and NLopt's random numbers
  RowValue objective_value;                 ///< of problem.objective
  std::vector<RowValue> constraint_values;  ///< one per constraint (unused for a sum)
  /// Per constraint and design: its absolute limit.
  std::vector<std::vector<double>> constraint_limits;
  /// Per sum constraint: its value at a design's variables (the caller knows the model).
  std::function<double(std::size_t constraint, std::int64_t design, std::span<const double> x)> design_sum;
};

/// The design of one evaluation: the outer case and the variables' values (in their units).
struct Point {
  std::int64_t design = 0;
  std::vector<double> x;
};

/// Runs one realisation of one sea state of a point; thread-safe and never throwing, like
/// study::RunFunction. spec.design is the outer case, spec.sea_state and spec.realisation key the sea.
using PointRun = std::function<study::RunRow(const Point&, const study::RunSpec&, const std::atomic<bool>&)>;

struct Evaluation {
  std::int64_t index = 0;  ///< in the history (validation evaluations count on after it)
  std::int64_t start = 0;  ///< which (design, start) optimiser asked for it
  std::int64_t design = 0;
  std::int64_t round = 0;  ///< the batch it went out in
  std::vector<double> x;
  double objective = nan;           ///< the aggregated statistic, in the metric's unit (not negated)
  std::vector<double> constraints;  ///< aggregated figure per constraint, in its unit
  std::vector<double> violation;  ///< per constraint: figure - limit (at_most) or limit - figure; <= 0 holds
  bool feasible = false;
  bool failed = false;  ///< a run failed or a statistic could not be estimated: +inf to the optimiser
  std::int64_t runs_failed = 0;
  bool validation = false;          ///< on the validation realisations
  std::vector<study::RunRow> runs;  ///< sea state slowest, then realisation
};

struct StartResult {
  std::int64_t start = 0, design = 0;
  std::vector<double> x0;
  std::int64_t first = -1;  ///< history index of its first evaluation (the starting design)
  std::int64_t best = -1;  ///< history index of its best: feasible and lowest objective, else least violation
  std::int64_t evaluations = 0;
  std::string outcome;                                       ///< NLopt's result, e.g. "XTOL_REACHED"
  std::int64_t validation_first = -1, validation_best = -1;  ///< indices into Result::validation
};

struct Result {
  std::vector<Evaluation> history;        ///< in order of evaluation (round, then start)
  std::vector<Evaluation> validation;     ///< per start: the starting design, then the best
  std::vector<StartResult> starts;        ///< design slowest, then start
  std::int64_t best = -1;                 ///< history index of the best of all starts
  std::vector<std::int64_t> design_best;  ///< per design: history index of the best of its starts, or -1
  std::int64_t rounds = 0, runs = 0;
  bool stopped = false;  ///< options.stop_requested ended it
};

/// Called on every rank after each round with the history so far and the evaluations of the round.
using RoundReport = std::function<void(const Result& so_far, std::int64_t round, std::int64_t evaluations)>;
/// Called on every rank with each batch's rows as submit returns them: what a journal keeps.
using RowsReport = std::function<void(std::span<const study::RunRow> rows)>;

/// The starting points of the starts (in the variables' units): start 0 at the variables' starts, start
/// k >= 1 at point k of the Sobol sequence over the bounds.
[[nodiscard]] std::vector<std::vector<double>> start_points(const Problem& problem);

/// Why a problem cannot be run by its algorithm (unknown name, constraints on an algorithm that takes
/// none, a local algorithm missing or not wanted), or empty.
[[nodiscard]] std::string check_algorithm(const Problem& problem);

/// Collective like study::submit: every rank calls it with the same settings and gets the same result,
/// for any ranks x threads. Deterministic (without max_time): run again, or replayed from journalled
/// rows, it takes the same steps.
[[nodiscard]] Result run(const study::MpiSession& mpi, const Settings& settings, const PointRun& point_run,
                         const study::ExecutorOptions& options = {}, const RoundReport& report = {},
                         const RowsReport& rows_report = {});

}  // namespace seacable::optimize
