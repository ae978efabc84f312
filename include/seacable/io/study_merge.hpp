// SPDX-License-Identifier: MIT
// Joining the files of a study's slices (`seacable run --slice K/N`, one per job of an array) into the
// results file of the whole study, equal table for table to the file of one uninterrupted run.
#pragma once

#include <filesystem>
#include <vector>

#include "seacable/io/study_results.hpp"

namespace seacable::io {

/// Checks that `slices` are the complete files of slices 1..N of this study (same digest and N, each K
/// once, every run of its slice ok or failed), before anything is written: throws ResultsError naming the
/// file and what is wrong otherwise (a missing slice, one still running, a file of another study). Then
/// creates `output`.partial and writes every run's row into it; the caller finishes it (StudyResults::finish)
/// to compute the case table and statistics as an uninterrupted run does.
[[nodiscard]] StudyResults merge_slices(const std::filesystem::path& output, const Provenance& provenance,
                                        const StudyInput& input, const study::Plan& plan,
                                        const std::vector<std::filesystem::path>& slices);

}  // namespace seacable::io
