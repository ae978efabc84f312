// SPDX-License-Identifier: MIT
// Weather windows on synthetic series whose windows are known by construction.
#include <catch2/catch.hpp>

#include "seacable/envelope/weather_windows.hpp"

using namespace seacable::envelope;

namespace {

/// Hourly records with the given Hs, the first `first_month_hours` in January, the rest in February.
std::vector<SeaRecord> hourly(const std::vector<double>& hs, std::size_t first_month_hours) {
  std::vector<SeaRecord> out;
  for (std::size_t i = 0; i < hs.size(); ++i)
    out.push_back({3600.0 * static_cast<double>(i), i < first_month_hours ? 1 : 2, hs[i], 8.0, 0.0});
  return out;
}

}  // namespace

TEST_CASE("weather windows of a known series are found exactly", "[envelope][windows]") {
  // Limit 2 m; an operation of 3 h. Workable hours (x) and not (.):
  //   hour: 0 1 2 3 4 5 6 7 8 9
  //         x x x . x x . x x x
  // Windows start at 0 (hours 0-2) and 7 (7-9); starts 0..7 (8 of them) end inside the series.
  const auto series = hourly({1, 1, 1, 3, 1, 1, 3, 1, 1, 1}, 5);
  const auto w = weather_windows(series, 3 * 3600.0, [](const SeaRecord&) { return 2.0; });
  REQUIRE(w.size() == 3);  // all, January, February
  const auto& all = w[0];
  CHECK(all.month == 0);
  CHECK(all.starts == 8);
  CHECK(all.share_with_window == Approx(2.0 / 8));
  // Waits from starts 0..7: 0, 6, 5, 4, 3, 2, 1, 0 hours. Mean 21/8 h; type-7 P90 of the sorted
  // 0, 0, 1, 2, 3, 4, 5, 6 at h = 0.9 x 7 = 6.3: 5 + 0.3 x 1 = 5.3 h.
  CHECK(all.mean_wait == Approx(21.0 / 8 * 3600));
  CHECK(all.p90_wait == Approx(5.3 * 3600));
  CHECK(all.censored == 0);
  const auto& january = w[1];  // starts 0..4
  CHECK(january.month == 1);
  CHECK(january.starts == 5);
  CHECK(january.share_with_window == Approx(1.0 / 5));
  CHECK(january.mean_wait == Approx((0 + 6 + 5 + 4 + 3) / 5.0 * 3600));
  const auto& february = w[2];  // starts 5..7
  CHECK(february.starts == 3);
  CHECK(february.share_with_window == Approx(1.0 / 3));
}

TEST_CASE("start times with no window before the series ends are censored", "[envelope][windows]") {
  // x x . . x : a 2 h operation has a window at 0 only; starts 1..3 never see one.
  const auto w =
      weather_windows(hourly({1, 1, 3, 3, 1}, 5), 2 * 3600.0, [](const SeaRecord&) { return 2.0; });
  REQUIRE_FALSE(w.empty());
  CHECK(w[0].starts == 4);
  CHECK(w[0].censored == 3);
  CHECK(w[0].mean_wait == 0.0);
  // The limit depends on the record (its Tp and heading through the envelope): here on the hour.
  const auto by_record = weather_windows(hourly({1, 1, 3, 3, 1}, 5), 2 * 3600.0,
                                         [](const SeaRecord& r) { return r.time >= 7200.0 ? 5.0 : 0.5; });
  CHECK(by_record[0].share_with_window == Approx(2.0 / 4));  // windows start at hours 2 and 3
  CHECK_THROWS(
      weather_windows(std::vector<SeaRecord>{{0, 1, 1, 8, 0}, {3600, 1, 1, 8, 0}, {9000, 1, 1, 8, 0}}, 3600.0,
                      [](const SeaRecord&) { return 2.0; }));
}
