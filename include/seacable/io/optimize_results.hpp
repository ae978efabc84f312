// SPDX-License-Identifier: MIT
// The /optimization group of a results file: every evaluation (design, objective, constraints, runs),
// every start's best, and the validation of the starting and best designs on fresh realisations
// (docs/results-format.md), written and read back for the final table.
#pragma once

#include <filesystem>
#include <ostream>

#include "seacable/io/load_study.hpp"
#include "seacable/io/provenance.hpp"
#include "seacable/optimize/optimizer.hpp"

namespace seacable::io {

/// Writes `output` (through `output.partial`, renamed when complete) with the optimisation's result.
void write_optimize_results(const std::filesystem::path& output, const Provenance& provenance,
                            const StudyInput& input, const optimize::Settings& settings,
                            const optimize::Result& result);

/// Whether a results file holds an /optimization group.
[[nodiscard]] bool has_optimization(const std::filesystem::path& results);

/// Prints the final table: per start (and overall) the starting and best designs with objective and
/// constraints on the fitted and the validation realisations.
void print_optimization_table(const std::filesystem::path& results, std::ostream& out);

}  // namespace seacable::io
