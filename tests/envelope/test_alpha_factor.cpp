// SPDX-License-Identifier: MIT
// DNV-ST-N001's alpha factor looked up in a table: the values the standard is quoted with (for T_R below
// 12 h: 0.68 / 0.76 / 0.80 at Hs 1-2 / 2-4 / above 4 m; below 24 h: 0.63 / 0.71 / ...) and its worked
// example (20 h at 2.5 m gives OP_WF = 1.8 m), from shared/reference/anchors.md (ST-N001 digest, after
// en.wikipedia.org/wiki/Weather_window).
#include <catch2/catch.hpp>
#include <cmath>

#include "seacable/envelope/alpha_factor.hpp"

using namespace seacable::envelope;

namespace {

constexpr double hour = 3600.0;

/// The two rows the digest gives; the third value of the 24 h row is not in it, so it is NaN here and
/// a lookup that strays into it shows.
AlphaTable quoted_rows() {
  AlphaTable t;
  t.reference_periods = {12 * hour, 24 * hour};
  t.hs_bands = {1.0, 2.0, 4.0};
  t.alpha = {{0.68, 0.76, 0.80}, {0.63, 0.71, NAN}};
  return t;
}

}  // namespace

TEST_CASE("alpha is read at the reference period's row and the design Hs's band", "[envelope][alpha]") {
  const auto t = quoted_rows();
  CHECK(alpha_factor(t, 10 * hour, 1.5) == 0.68);
  CHECK(alpha_factor(t, 10 * hour, 2.0) == 0.76);  // a band holds from its lower end
  CHECK(alpha_factor(t, 10 * hour, 3.9) == 0.76);
  CHECK(alpha_factor(t, 10 * hour, 4.0) == 0.80);
  CHECK(alpha_factor(t, 10 * hour, 6.5) == 0.80);  // the last band is open upwards
  CHECK(alpha_factor(t, 20 * hour, 1.5) == 0.63);
  CHECK(alpha_factor(t, 20 * hour, 2.5) == 0.71);
  CHECK(std::isnan(alpha_factor(t, 20 * hour, 5.0)));  // the value the digest leaves out
  // A row holds for T_R below its period ("T_R < 12 h"): 12 h itself is in the next row.
  CHECK(alpha_factor(t, 12 * hour, 1.5) == 0.63);
  // Beyond the last row the table gives nothing (DNV-ST-N001: T_R of 72 h and more is not
  // weather-restricted; here the table ends at 24 h).
  CHECK(std::isnan(alpha_factor(t, 24 * hour, 1.5)));
  // Below the first band: the first band's alpha, the smallest of its row (the safe side).
  CHECK(alpha_factor(t, 10 * hour, 0.5) == 0.68);
  CHECK(std::isnan(alpha_factor(t, 10 * hour, NAN)));  // no design limit (below the searched range)
}

TEST_CASE("the forecast limit of the worked example: 20 h at 2.5 m gives OP_WF = 1.8 m",
          "[envelope][alpha]") {
  auto t = quoted_rows();
  t.operation = 10 * hour, t.contingency = 10 * hour;  // T_R = T_POP + T_C = 20 h
  CHECK(reference_period(t) == 20 * hour);
  // 0.71 x 2.5 = 1.775, which the example gives to one decimal as 1.8 m.
  CHECK_THAT(forecast_limit(t, 2.5), Catch::Matchers::WithinAbs(1.775, 1e-12));
  CHECK_THAT(forecast_limit(t, 2.5), Catch::Matchers::WithinAbs(1.8, 0.05));
  CHECK(std::isnan(forecast_limit(t, NAN)));
}
