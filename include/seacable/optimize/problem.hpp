// SPDX-License-Identifier: MIT
// A design optimisation as input values: the continuous variables (model key paths with bounds), the
// objective and constraints (statistics of run metrics over the study's sea states, as in the envelope's
// criteria), the NLopt algorithm, its stopping rules and the starts (docs/optimization.md).
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "seacable/envelope/envelope.hpp"
#include "seacable/study/study.hpp"

namespace seacable::optimize {

inline constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// One continuous design variable: a number of the model at a key path, within bounds.
struct Variable {
  std::string path{};  ///< e.g. "points[buoy].volume"
  double low = nan, high = nan;
  double start = nan;  ///< of start 0; NaN: the middle of the bounds
  /// The variable's typical change: the optimiser works in (value - low) / scale, and local algorithms
  /// take a first step of a tenth of it. NaN: high - low.
  double scale = nan;
  std::size_t line = 0;  ///< where declared, for messages
};

/// How the per-sea-state statistics combine into one figure.
enum class Aggregate {
  weighted,  ///< the probability-weighted mean over the sea states (a scatter diagram's probabilities)
  worst      ///< the worst sea state: the largest for a minimised figure or an at_most constraint
};

enum class Goal { minimise, maximise };

/// Which figure of a constraint's statistic is held to its limit.
enum class Bound {
  estimate,  ///< the statistic itself
  confident  ///< the end of its confidence interval facing the limit (upper for at_most)
};

struct Objective {
  envelope::Criterion criterion{};  ///< metric, statistic, level, event (requirement and limit unused)
  Aggregate over = Aggregate::weighted;
  Goal goal = Goal::minimise;
};

struct Constraint {
  envelope::Criterion criterion{};  ///< with its requirement and limit (absolute, or a fraction `of`)
  Aggregate over = Aggregate::worst;
  Bound bound = Bound::estimate;
  /// A design constraint instead of a statistic: the sum of these model numbers (e.g. buoy volumes) is
  /// held to the limit, with no run needed for it.
  std::vector<std::string> sum{};
};

struct Stopping {
  std::int64_t max_evaluations = 100;  ///< per start
  double xtol_rel = 1e-4;              ///< relative change of the (scaled) variables; 0: not used
  double ftol_rel = 0.0;               ///< relative change of the objective; 0: not used
  double max_time = 0.0;               ///< s per start; 0: none (a time limit is not reproducible)
};

/// A discrete choice (a number of buoys, a line type): model keys it sets and buoys it leaves out; each
/// case is optimised on its own in the continuous variables (its outer loop is the design variants').
struct Case {
  std::string name{};
  std::vector<std::string> paths{};          ///< model key paths the case sets
  std::vector<study::FactorValue> values{};  ///< one per path, written as if typed there
  std::vector<std::string> removed_buoys{};  ///< the model's buoys the case leaves out
  /// Per variable: whether this case optimises it (false when it is a number of a buoy left out; it then
  /// stays at its start value in the history and acts on nothing).
  std::vector<char> active{};
};

struct Problem {
  std::vector<Variable> variables{};
  Objective objective{};
  std::vector<Constraint> constraints{};
  std::string algorithm = "LN_COBYLA";  ///< an NLopt name
  std::string local_algorithm{};        ///< the subsidiary of AUGLAG and MLSL
  std::int64_t starts = 1;              ///< start 0 at the variables' starts, the rest from a Sobol set
  Stopping stopping{};
  std::int64_t validation_realisations = 0;  ///< fresh realisations per sea state; 0: the study's count
  /// The outer discrete cases; empty: one, the model as written.
  std::vector<Case> cases{};
};

[[nodiscard]] const char* aggregate_name(Aggregate a) noexcept;

/// Short texts for tables, e.g. "minimise top_tension_max mpm (weighted over sea states)".
[[nodiscard]] std::string describe(const Objective& objective);
[[nodiscard]] std::string describe(const Constraint& constraint);

}  // namespace seacable::optimize
