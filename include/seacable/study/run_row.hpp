// SPDX-License-Identifier: MIT
// What one run of a study produces: a fixed-size row that travels between ranks as bytes and lands in
// row `run_id` of the results file's run table.
#pragma once

#include <cstdint>
#include <type_traits>

#include "seacable/cable/run_metrics.hpp"

namespace seacable::study {

/// 0 is "not run yet": the run table is created zero-filled, so a row still 0 after a kill is re-run.
enum class RunState : std::int32_t { pending = 0, ok = 1, failed = 2 };

/// Which analysis produced a row's figures (0: none, a run that threw before giving any).
enum class RunAnalysis : std::int32_t { none = 0, time = 1, frequency = 2 };

struct RunRow {
  std::int32_t status = 0;    ///< a RunState
  std::int32_t attempt = 0;   ///< 1 for a run done in one go (kept for a future retry policy)
  std::int32_t analysis = 0;  ///< a RunAnalysis: screened runs are one or the other
  std::int32_t reserved = 0;  ///< keeps the row free of padding bytes (it travels and is journalled as bytes)
  std::int64_t run_id = 0, case_id = 0, design = 0, sea_state = 0, realisation = 0;
  /// A fingerprint of the run's random sea (the first draw of its realisation key): equal for every
  /// design that meets the same sea, different for different seas.
  std::uint64_t sea_seed = 0;
  double wall_time = 0.0;           ///< s
  double static_top_tension = 0.0;  ///< N
  /// -: the largest top tension over the static one (the dynamic amplification factor)
  double dynamic_amplification = 0.0;
  /// N: the Rayleigh (Ochi) most probable maximum of the top tension from this run's own record,
  /// mean + std sqrt(2 ln(T / Tz)).
  double top_tension_rayleigh_mpm = 0.0;
  cable::RunMetrics metrics{};
  char message[200] = {};  ///< why a run failed; empty when ok
};

static_assert(std::is_trivially_copyable_v<RunRow> && std::is_standard_layout_v<RunRow>,
              "a run row must travel between ranks as plain bytes");

}  // namespace seacable::study
