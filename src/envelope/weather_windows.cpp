// SPDX-License-Identifier: MIT
// Weather windows in a series of sea states.
#include "seacable/envelope/weather_windows.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seacable::envelope {

std::vector<WindowStatistics> weather_windows(std::span<const SeaRecord> series, double needed,
                                              const std::function<double(const SeaRecord&)>& limit) {
  std::vector<WindowStatistics> out;
  const std::size_t n = series.size();
  if (n < 2) return out;
  const double dt = series[1].time - series[0].time;
  for (std::size_t i = 1; i < n; ++i)
    if (std::abs(series[i].time - series[i - 1].time - dt) > 1e-6 * std::abs(dt) || !(dt > 0))
      throw std::invalid_argument("a weather-window series must be evenly spaced in time");
  // Records a window must hold workable: those covering [t, t + needed).
  const auto span = static_cast<std::size_t>(std::max(1.0, std::ceil(needed / dt - 1e-9)));
  std::vector<char> workable(n);
  for (std::size_t i = 0; i < n; ++i)
    workable[i] = series[i].hs <= limit(series[i]) + 1e-9;
  // run[i]: workable records from i on, unbroken.
  std::vector<std::size_t> run(n + 1, 0);
  for (std::size_t i = n; i-- > 0;)
    run[i] = workable[i] ? run[i + 1] + 1 : 0;
  // A start is counted only where the operation would end inside the series.
  const std::size_t starts = n >= span ? n - span + 1 : 0;
  std::vector<char> window(starts);
  for (std::size_t i = 0; i < starts; ++i)
    window[i] = run[i] >= span;
  std::vector<double> wait(starts, -1.0);  // -1: no window before the series ends
  double next = -1.0;
  for (std::size_t i = starts; i-- > 0;) {
    if (window[i]) next = series[i].time;
    wait[i] = next < 0 ? -1.0 : next - series[i].time;
  }
  for (int month = 0; month <= 12; ++month) {
    WindowStatistics s;
    s.month = month;
    std::vector<double> waits;
    std::int64_t with = 0;
    for (std::size_t i = 0; i < starts; ++i) {
      if (month != 0 && series[i].month != month) continue;
      ++s.starts;
      with += window[i] ? 1 : 0;
      if (wait[i] < 0)
        ++s.censored;
      else
        waits.push_back(wait[i]);
    }
    if (s.starts == 0) continue;
    s.share_with_window = static_cast<double>(with) / static_cast<double>(s.starts);
    if (!waits.empty()) {
      const double levels[] = {90.0};
      const auto summary = study::summarise(waits, levels);
      s.mean_wait = summary.mean;
      s.p90_wait = summary.percentiles.front();
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace seacable::envelope
