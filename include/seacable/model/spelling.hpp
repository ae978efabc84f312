// SPDX-License-Identifier: MIT
// 'Did you mean' suggestions for misspelt keys and names: typos are the commonest error in study files.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace seacable::model {

/// Edit distance between two strings: insertions, deletions, substitutions and adjacent transpositions.
[[nodiscard]] std::size_t edit_distance(std::string_view a, std::string_view b);

/// The candidate nearest to `word`, if it is near enough to be a plausible typo (at most one edit per
/// three characters, at least one); ties go to the first candidate.
[[nodiscard]] std::optional<std::string> nearest(std::string_view word,
                                                 const std::vector<std::string>& candidates);

}  // namespace seacable::model
