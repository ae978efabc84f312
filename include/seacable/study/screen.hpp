// SPDX-License-Identifier: MIT
// analysis = "screen": each run evaluated in the frequency domain first and repeated in the time domain,
// with the seas it would have had anyway, where a criterion's figure is near its limit or has no
// frequency-domain estimate (docs/frequency-domain.md, Screening).
#pragma once

#include <atomic>
#include <filesystem>
#include <functional>
#include <span>
#include <vector>

#include "seacable/model/model.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/run_row.hpp"
#include "seacable/waves/random_stream.hpp"

namespace seacable::study {

/// A criterion as the screen sees it: its figure of a run row and its absolute limit per design variant.
struct ScreenLimit {
  std::function<double(const RunRow&)> value;
  std::vector<double> limits;  ///< one per design, in the figure's unit
  /// False when the frequency domain gives no estimate of the figure: every run then goes to the time
  /// domain.
  bool estimated = true;
};

/// Whether the frequency-domain row `row` (of design `row.design`) must be confirmed in the time domain:
/// it failed, or some criterion has no estimate, a non-finite figure, a zero limit (no relative distance)
/// or |value / limit - 1| <= margin.
[[nodiscard]] bool needs_time_domain(const RunRow& row, std::span<const ScreenLimit> limits, double margin);

/// One screened run of `model` (any analysis setting): the frequency-domain row when it is clear of every
/// limit, else the time-domain row of the same realisation key. Deterministic in (model, spec, key), so
/// the same on any ranks and threads. Throws as run_model does; a cancelled time-domain run gives a
/// pending row.
[[nodiscard]] RunRow screened_run(const model::Model& model, const std::filesystem::path& base_directory,
                                  const RunSpec& spec, const waves::RealisationKey& key, double record,
                                  std::span<const ScreenLimit> limits, double margin,
                                  const std::atomic<bool>* cancel);

}  // namespace seacable::study
