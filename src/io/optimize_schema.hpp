// SPDX-License-Identifier: MIT
// The schema of a study file's [optimize] table (private to io): read into plain values, turned into an
// optimize::Problem by load_study once the model is known (make_optimize).
#pragma once

#include <functional>
#include <optional>

#include "schema.hpp"
#include "seacable/optimize/problem.hpp"
#include "study_values.hpp"

namespace seacable::io::detail {

struct VariableInput {
  std::string path;
  std::vector<double> bounds;
  std::optional<double> start, scale;
};

/// What an objective or a constraint measures: a statistic of a run metric over the realisations of
/// each sea state (the envelope criteria's statistics), aggregated over the sea states.
struct ObjectiveInput {
  std::string metric;
  envelope::Statistic statistic = envelope::Statistic::mpm;
  std::optional<double> level;
  envelope::Event event = envelope::Event::slack;
  optimize::Aggregate over = optimize::Aggregate::weighted;
  optimize::Goal goal = optimize::Goal::minimise;
};

struct ConstraintInput {
  std::string metric;
  envelope::Statistic statistic = envelope::Statistic::mpm;
  std::optional<double> level;
  envelope::Event event = envelope::Event::slack;
  optimize::Aggregate over = optimize::Aggregate::worst;
  envelope::Requirement requirement = envelope::Requirement::at_most;
  std::optional<double> limit;
  std::string of;
  optimize::Bound bound = optimize::Bound::estimate;
  std::vector<std::string> sum;
};

/// A discrete case: model keys it sets, and the buoys it keeps.
struct CaseInput {
  std::string name;
  std::optional<std::vector<std::string>> buoys;
  std::vector<std::string> paths;
  std::vector<study::FactorValue> values;
};

struct OptimizeTable {
  std::string algorithm = "LN_COBYLA";
  std::string local_algorithm;
  std::int64_t starts = 1;
  std::int64_t max_evaluations = 100;
  double xtol_rel = 1e-4;
  double ftol_rel = 0.0;
  double max_time = 0.0;
  std::int64_t validation_realisations = 0;
  std::vector<VariableInput> variables;
  ObjectiveInput objective;
  std::vector<ConstraintInput> constraints;
  std::vector<CaseInput> cases;
};

/// Every key of [optimize]; built once, on first use.
const TableSchema<OptimizeTable>& optimize_schema();

using Error = std::function<void(const std::string&, const std::string&, const std::string&)>;

/// The cases of [optimize] checked against the model (`root`): the buoys they keep exist, their paths
/// fit the model without the buoys they leave out; each with the variables it optimises.
std::vector<optimize::Case> make_cases(const OptimizeTable& in,
                                       const std::vector<optimize::Variable>& variables,
                                       const toml::table& root, const Error& error);
/// Whether a key path is a number of buoy `buoy` (`buoys[NAME]...`), or of one of `removed`.
bool names_buoy(const std::string& path, const std::string& buoy);
bool names_removed_buoy(const std::string& path, const std::vector<std::string>& removed);
/// Takes the named buoys out of a model document.
void remove_buoys(toml::table& root, const std::vector<std::string>& removed);

/// The problem of [optimize]: variables with bounds checked, metrics known, key paths in the model
/// (`root`, the file without [study]), the algorithm able to take the problem. Faults go to `error`
/// (key, value, message), their lines from `line`.
optimize::Problem make_optimize(
    const OptimizeTable& in, const toml::table& root,
    const std::function<void(const std::string&, const std::string&, const std::string&)>& error,
    const std::function<std::size_t(const std::string&)>& line);

}  // namespace seacable::io::detail
