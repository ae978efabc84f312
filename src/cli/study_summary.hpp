// SPDX-License-Identifier: MIT
// Reading a study's results file back for people: the headline table that `run` prints at the end and
// `info results.h5` prints on demand, and the CSV export of the case table.
#pragma once

#include <filesystem>
#include <ostream>

namespace seacable::cli {

/// Prints what the file holds (study, counts, failures) and one line per case with the headline
/// statistics (top tension: mean of maxima, Gumbel MPM; payload; slack and snap probability); for the
/// file of a single run or a model description, what it is.
void print_study_summary(const std::filesystem::path& results, std::ostream& out);

/// Writes the case table with every statistic as CSV, one row per case, a header line first.
void write_case_csv(const std::filesystem::path& results, std::ostream& out);

/// Whether the file is an HDF5 file (by its signature): a results file, rather than a model to describe.
[[nodiscard]] bool is_study_results(const std::filesystem::path& results);

}  // namespace seacable::cli
