// SPDX-License-Identifier: MIT
// Workability from a scatter diagram against a hand sum, at one heading and over a heading distribution,
// and the limit between and outside the envelope's peak periods.
#include <catch2/catch.hpp>

#include "seacable/envelope/workability.hpp"

using namespace seacable::envelope;

namespace {

CellLimit cell(std::int64_t design, std::int64_t heading, std::int64_t tp, double last_pass) {
  CellLimit c;
  c.design = design, c.heading_index = heading, c.tp_index = tp, c.last_pass = last_pass;
  return c;
}

}  // namespace

TEST_CASE("workability is the scatter's probability inside the envelope: a hand sum",
          "[envelope][workability]") {
  Envelope e;
  e.tp = {10.0, 7.0};  // not in order: the limit looks periods up by value
  e.headings = {0.0, 1.5707963267948966};
  const std::vector<CellLimit> cells{cell(0, 1, 0, 4.0), cell(0, 1, 1, 3.5), cell(0, 0, 0, 9.0),
                                     cell(0, 0, 1, 9.0), cell(1, 1, 0, 3.0), cell(1, 1, 1, NAN)};
  CHECK(limit_at(e, cells, 0, 1, 7.0) == 3.5);
  CHECK(limit_at(e, cells, 0, 1, 8.5) == 3.5);   // between: the smaller of 3.5 and 4.0
  CHECK(limit_at(e, cells, 0, 1, 12.0) == 0.0);  // outside the envelope's periods: not shown workable
  CHECK(limit_at(e, cells, 1, 1, 7.0) == 0.0);   // not even hs_min passed
  ScatterDiagram s;
  s.heading_index = 1;
  s.rows = {{1.0, 7.0, 0.15}, {1.5, 8.5, 0.20},  {2.0, 7.0, 0.10},  {2.5, 10.0, 0.15},
            {3.0, 8.5, 0.15}, {3.5, 10.0, 0.10}, {4.5, 10.0, 0.10}, {2.0, 12.0, 0.05}};
  // Design 0 by hand: every row but (4.5, 10) above 4.0 and (2.0, 12) outside: 1 - 0.10 - 0.05.
  CHECK_THAT(workability(e, cells, 0, s), Catch::Matchers::WithinAbs(0.85, 1e-12));
  // Design 1: Tp 7 has no limit, so neither has 8.5 (the smaller); at Tp 10 (3 m) only (2.5, 10): 0.15.
  CHECK_THAT(workability(e, cells, 1, s), Catch::Matchers::WithinAbs(0.15, 1e-12));
  // Probabilities are normalised: doubling them all changes nothing.
  for (auto& r : s.rows)
    r.probability *= 2;
  CHECK_THAT(workability(e, cells, 0, s), Catch::Matchers::WithinAbs(0.85, 1e-12));
  s.heading_index = 0;  // head seas: limits of 9 m hold every row within the periods
  CHECK_THAT(workability(e, cells, 0, s), Catch::Matchers::WithinAbs(0.95, 1e-12));
}

TEST_CASE("a sea between two envelope headings takes the smaller of their limits",
          "[envelope][workability]") {
  Envelope e;
  e.tp = {8.0};
  e.headings = {0.0, 1.5707963267948966};  // 0 and 90 deg
  const std::vector<CellLimit> cells{cell(0, 0, 0, 5.0), cell(0, 1, 0, 2.0)};
  constexpr double deg = 3.14159265358979323846 / 180.0;
  CHECK(limit_for_heading(e, cells, 0, 0.0, 8.0) == 5.0);
  CHECK(limit_for_heading(e, cells, 0, 360.0 * deg, 8.0) == 5.0);  // the same heading, once round
  CHECK(limit_for_heading(e, cells, 0, 90.0 * deg, 8.0) == 2.0);
  CHECK(limit_for_heading(e, cells, 0, 30.0 * deg, 8.0) == 2.0);   // between 0 and 90
  CHECK(limit_for_heading(e, cells, 0, 200.0 * deg, 8.0) == 2.0);  // between 90 and 360
  CHECK(limit_for_heading(e, cells, 0, -10.0 * deg, 9.0) == 0.0);  // a period outside the envelope's
}

TEST_CASE("workability over a heading distribution is the hand sum of P(Hs, Tp) x P(heading)",
          "[envelope][workability]") {
  Envelope e;
  e.tp = {10.0, 7.0};
  e.headings = {0.0, 1.5707963267948966};  // 0 and 90 deg
  const std::vector<CellLimit> cells{cell(0, 1, 0, 4.0), cell(0, 1, 1, 3.5), cell(0, 0, 0, 9.0),
                                     cell(0, 0, 1, 9.0)};
  ScatterDiagram s;
  s.rows = {{1.0, 7.0, 0.15}, {1.5, 8.5, 0.20},  {2.0, 7.0, 0.10},  {2.5, 10.0, 0.15},
            {3.0, 8.5, 0.15}, {3.5, 10.0, 0.10}, {4.5, 10.0, 0.10}, {2.0, 12.0, 0.05}};
  constexpr double deg = 3.14159265358979323846 / 180.0;
  // By hand: at 0 deg every row within the periods is workable (limits 9 m): 0.95; at 90 deg all but
  // (4.5, 10) and (2.0, 12): 0.85 (the first test's sum); 45 deg lies between them and takes the smaller
  // limits, those of 90 deg: 0.85. So 0.5 x 0.95 + 0.3 x 0.85 + 0.2 x 0.85 = 0.90.
  s.heading_distribution = {{0.0, 0.5}, {90.0 * deg, 0.3}, {45.0 * deg, 0.2}};
  s.heading_index = 1;  // not used with a distribution
  CHECK_THAT(workability(e, cells, 0, s), Catch::Matchers::WithinAbs(0.90, 1e-12));
  // The heading probabilities are normalised too, and a heading once round is the same heading.
  s.heading_distribution = {{360.0 * deg, 1.0}, {90.0 * deg, 0.6}, {45.0 * deg, 0.4}};
  CHECK_THAT(workability(e, cells, 0, s), Catch::Matchers::WithinAbs(0.90, 1e-12));
  // One heading with all the probability is the single-heading figure.
  s.heading_distribution = {{90.0 * deg, 1.0}};
  CHECK_THAT(workability(e, cells, 0, s), Catch::Matchers::WithinAbs(0.85, 1e-12));
}
