// SPDX-License-Identifier: MIT
// The /envelope group of a results file: every evaluated sea state with its runs and statistics, and the
// limiting-Hs table with intervals and governing criteria (docs/results-format.md), written and read back.
#pragma once

#include <filesystem>
#include <ostream>

#include "seacable/envelope/search.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/provenance.hpp"
#include "seacable/study/plan.hpp"

namespace seacable::io {

/// Writes `output` (through `output.partial`, renamed when complete) with the search's result.
void write_envelope_results(const std::filesystem::path& output, const Provenance& provenance,
                            const StudyInput& input, const study::Plan& plan,
                            const envelope::SearchSettings& settings, const envelope::SearchResult& result);

/// Whether a results file holds an /envelope group.
[[nodiscard]] bool has_envelope(const std::filesystem::path& results);

/// Prints the limiting-Hs table of each design variant: Tp rows x heading columns, each limit with the
/// letter of its governing criterion, then the criteria and the marks' meaning.
void print_envelope_table(const std::filesystem::path& results, std::ostream& out);

/// Writes the limits table as CSV, one row per cell with its design's factor values, a header line first.
void write_envelope_csv(const std::filesystem::path& results, std::ostream& out);

}  // namespace seacable::io
