// SPDX-License-Identifier: MIT
// A study as input values: design factors addressed by key path in the base model, how their values are
// combined, the sea states, the realisations of each, and which statistics to keep.
#pragma once

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace seacable::study {

/// A value a factor gives its key: a number (an integer when the key is one), or a word such as
/// "implicit".
using FactorValue = std::variant<double, std::string>;

enum class Distribution { uniform, normal, lognormal };

/// One design parameter of a study: a key of the base model (a TOML path such as `points[subsea_unit].mass`
/// or `lines[0].segments`; array elements by index or by name) and the values it takes.
struct Factor {
  std::string path{};
  /// Levels for grid and cases designs: the list given, or `count` values spaced evenly over `range`.
  std::vector<FactorValue> values{};
  /// For Latin hypercube and Sobol designs: the distribution sampled. Uniform over [low, high]; normal
  /// and lognormal of mean and std (lognormal: of the value itself, not of its logarithm).
  Distribution distribution = Distribution::uniform;
  double low = std::numeric_limits<double>::quiet_NaN(), high = std::numeric_limits<double>::quiet_NaN();
  double mean = std::numeric_limits<double>::quiet_NaN(), std = std::numeric_limits<double>::quiet_NaN();
  std::size_t line = 0;  ///< where the factor is declared, for messages about the models it makes
};

/// How the factors' values combine into design variants.
enum class DesignRule {
  grid,             ///< every combination of the factors' levels (the first factor varies slowest)
  cases,            ///< an explicit list of value rows, one value per factor
  latin_hypercube,  ///< `samples` points, one per stratum of each factor
  sobol             ///< the first `samples` points of the Sobol sequence (Boost.Random)
};

/// One sea state: significant height, peak period and mean wave direction (towards, radians), with its
/// probability of occurrence when it comes from a scatter diagram.
struct SeaState {
  double hs = 0.0;
  double tp = 0.0;
  double heading = 0.0;
  double probability = 1.0;
};

struct Study {
  std::string name{};
  std::vector<Factor> factors{};
  DesignRule design = DesignRule::grid;
  std::int64_t samples = 0;                       ///< design points of latin_hypercube and sobol
  std::vector<std::vector<FactorValue>> cases{};  ///< rows of the cases design
  /// None: the base model's own sea is the one sea state. Each sets [sea.spectrum] hs, tp and heading.
  std::vector<SeaState> sea_states{};
  std::int64_t realisations = 1;  ///< random seas per case
  std::int64_t seed = 1;          ///< the study seed of every realisation key
  /// Run metrics whose statistics the case table keeps; empty: all.
  std::vector<std::string> metrics{};
  std::vector<double> percentiles{50.0, 90.0, 99.0};  ///< levels of the case percentiles, in [0, 100]
  double confidence = 0.9;                            ///< of the bootstrap intervals of the Gumbel estimates
  std::int64_t bootstrap_resamples = 1000;
  /// Runs whose time series the results file keeps (run ids); the rest keep their metrics only.
  std::vector<std::int64_t> time_series_runs{};
};

}  // namespace seacable::study
