// SPDX-License-Identifier: MIT
// Weather windows from a hindcast or measured series of sea states: for an operation of a stated duration
// plus contingency, the share of start times that have a window and the waiting time for one, by month
// (docs/envelope.md, Weather windows).
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "seacable/envelope/decision.hpp"

namespace seacable::envelope {

/// One record of the series: when (s since 1970-01-01 UTC), which month (1 to 12), and the sea state.
struct SeaRecord {
  double time = 0.0;  ///< s
  int month = 1;
  double hs = 0.0, tp = 0.0, heading = 0.0;  ///< m, s, rad
};

/// The windows of one month of start times (month 0: all of them).
struct WindowStatistics {
  int month = 0;
  std::int64_t starts = 0;  ///< start times in the month with the whole operation inside the series
  double share_with_window = statistics_detail::nan;  ///< of those, the share at which a window starts
  double mean_wait = statistics_detail::nan;          ///< s: mean time from a start to the next window
  double p90_wait = statistics_detail::nan;           ///< s: its 90th percentile (type 7)
  std::int64_t censored = 0;  ///< start times after which no window comes before the series ends (no wait)
};

/// A record is workable when its Hs is at most `limit(record)`. A window starts at record i when the
/// records covering [t_i, t_i + needed) are all workable (the record at t is taken to hold for one interval
/// of the series, which must be evenly spaced). The wait from record i is t_j - t_i for the first j >= i at
/// which a window starts. Returns month 0 (all) first, then every month that has start times.
[[nodiscard]] std::vector<WindowStatistics> weather_windows(
    std::span<const SeaRecord> series, double needed, const std::function<double(const SeaRecord&)>& limit);

}  // namespace seacable::envelope
