// SPDX-License-Identifier: MIT
// A slice of a study's plan: the K-th of N contiguous blocks of run ids. A job array splits a study too big
// for one allocation into N independent jobs, one slice each, and `seacable merge` joins their files.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>

namespace seacable::study {

struct Slice {
  std::int64_t index = 1;  ///< K, from 1
  std::int64_t count = 1;  ///< N >= K

  /// The run ids [first, end) of this slice of a plan of `runs` runs: contiguous, in order, the N slices
  /// together cover every run once, and their sizes differ by at most one.
  [[nodiscard]] std::int64_t first(std::int64_t runs) const noexcept { return runs * (index - 1) / count; }
  [[nodiscard]] std::int64_t end(std::int64_t runs) const noexcept { return runs * index / count; }
};

/// Parses "K/N" with 1 <= K <= N (decimal integers, nothing else); nullopt on anything else.
[[nodiscard]] std::optional<Slice> parse_slice(std::string_view text);

}  // namespace seacable::study
