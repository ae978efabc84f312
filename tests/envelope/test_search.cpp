// SPDX-License-Identifier: MIT
// The search against criteria with known limits: every cell's limit within hs_step, the governing
// criterion right, the same answer on any thread count, the brute-force grid's answer for fewer runs,
// realisations added where undecided, non-monotone cells reported.
#include <catch2/catch.hpp>
#include <cstring>

#include "analytic_case.hpp"

using namespace seacable;
using namespace seacable::envelope;

namespace {

/// The exact limit of a cell: the smaller of the tension limit 3 / gain and the event's Hs.
double known_limit(const SeaStateQuery& q) {
  return std::min(testing::tension_limit / testing::gain(q), testing::event_hs(q));
}

SeaStateQuery cell_query(const SearchSettings& s, const CellLimit& c) {
  SeaStateQuery q;
  q.design = c.design, q.heading_index = c.heading_index, q.tp_index = c.tp_index;
  q.tp = s.envelope.tp[static_cast<std::size_t>(c.tp_index)];
  q.heading = s.envelope.headings[static_cast<std::size_t>(c.heading_index)];
  return q;
}

SearchResult run_search(const SearchSettings& s, int threads) {
  const study::MpiSession serial;
  study::ExecutorOptions options;
  options.threads = threads;
  return search(serial, s, testing::analytic_run, options);
}

}  // namespace

TEST_CASE("the search finds every cell's analytic limit within hs_step", "[envelope][search]") {
  const auto s = testing::analytic_settings();
  const auto result = run_search(s, 1);
  REQUIRE(result.cells.size() == 2 * 2 * 3);
  REQUIRE_FALSE(result.stopped);
  for (const auto& c : result.cells) {
    const auto q = cell_query(s, c);
    const double limit = known_limit(q);
    INFO("design " << c.design << " heading " << c.heading_index << " tp " << c.tp_index << ": limit "
                   << limit);
    // The bracket holds the limit and is one level wide (1e-9: rounding of the levels hs_min + k step).
    REQUIRE(std::isfinite(c.last_pass));
    REQUIRE(std::isfinite(c.first_fail));
    CHECK(c.last_pass <= limit + 1e-9);
    CHECK(c.first_fail > limit - 1e-9);
    CHECK(c.first_fail - c.last_pass == Approx(s.envelope.hs_step).margin(1e-9));
    const bool tension_governs = testing::tension_limit / testing::gain(q) < testing::event_hs(q);
    CHECK(c.governing == (tension_governs ? 0 : 1));
    CHECK_FALSE(c.undecided);
    CHECK_FALSE(c.non_monotone);
  }
}

TEST_CASE("the search gives the same answer on 1 and 2 threads", "[envelope][search]") {
  const auto s = testing::analytic_settings();
  const auto one = run_search(s, 1), two = run_search(s, 2);
  REQUIRE(one.sea_states.size() == two.sea_states.size());
  CHECK(one.rounds == two.rounds);
  CHECK(one.runs == two.runs);
  for (std::size_t i = 0; i < one.cells.size(); ++i) {
    CHECK(one.cells[i].last_pass == two.cells[i].last_pass);
    CHECK(one.cells[i].first_fail == two.cells[i].first_fail);
    CHECK(one.cells[i].governing == two.cells[i].governing);
  }
  for (std::size_t i = 0; i < one.sea_states.size(); ++i)
    for (std::size_t k = 0; k < one.sea_states[i].criteria.size(); ++k) {
      CHECK(one.sea_states[i].criteria[k].estimate == two.sea_states[i].criteria[k].estimate);
      CHECK(one.sea_states[i].criteria[k].high == two.sea_states[i].criteria[k].high);
    }
}

TEST_CASE("the search agrees with the brute-force grid for a fraction of its runs", "[envelope][search]") {
  auto s = testing::analytic_settings();
  const auto found = run_search(s, 2);
  s.full_grid = true;
  const auto grid = run_search(s, 2);
  REQUIRE(found.cells.size() == grid.cells.size());
  for (std::size_t i = 0; i < found.cells.size(); ++i) {
    CHECK(found.cells[i].last_pass == grid.cells[i].last_pass);
    CHECK(found.cells[i].first_fail == grid.cells[i].first_fail);
    CHECK(found.cells[i].governing == grid.cells[i].governing);
  }
  // 36 levels: bisection needs ceil(log2(37)) = 6 sea states per cell, the grid 36.
  CHECK(static_cast<double>(found.runs) <= 0.3 * static_cast<double>(grid.runs));
  CHECK(found.rounds <= 6);
}

TEST_CASE("realisations are added while a criterion straddles its limit, and undecided is reported",
          "[envelope][search]") {
  SearchSettings s;
  s.envelope.tp = {8.0};
  s.envelope.headings = {0.0};
  s.envelope.hs_min = 1.0, s.envelope.hs_max = 3.0, s.envelope.hs_step = 1.0;
  s.envelope.realisations_first = 4, s.envelope.realisations_max = 16;
  Criterion mean;
  mean.metric = "top_tension_max", mean.statistic = Statistic::mean, mean.limit = 2.0;
  s.envelope.criteria = {mean};
  // Hs x (1 +- 0.5 alternating): the mean is Hs exactly; at Hs = 2 the interval always holds the limit.
  s.rules = {{mean, {2.0}, [](const study::RunRow& r) { return r.metrics.top_tension_max; }}};
  const SeaStateRun run = [](const SeaStateQuery& q, const study::RunSpec& spec, const std::atomic<bool>&) {
    study::RunRow row;
    row.status = static_cast<std::int32_t>(study::RunState::ok);
    row.metrics.top_tension_max = q.hs * (spec.realisation % 2 == 0 ? 1.5 : 0.5);
    return row;
  };
  const study::MpiSession serial;
  const auto result = search(serial, s, run);
  REQUIRE(result.cells.size() == 1);
  const auto& c = result.cells[0];
  CHECK(c.last_pass == 1.0);
  CHECK(c.first_fail == 2.0);
  CHECK(c.undecided);
  CHECK(c.governing == 0);
  const auto at_two = std::find_if(result.sea_states.begin(), result.sea_states.end(),
                                   [](const EvaluatedSeaState& st) { return st.query.hs_index == 1; });
  REQUIRE(at_two != result.sea_states.end());
  CHECK(at_two->realisations == 16);  // 4, 8, 16: doubled up to the maximum
  CHECK(at_two->decision == Decision::undecided);
}

TEST_CASE("a cell whose criterion falls with Hs is reported non-monotone", "[envelope][search]") {
  SearchSettings s;
  s.envelope.tp = {8.0, 9.0};
  s.envelope.headings = {0.0};
  s.envelope.hs_min = 0.5, s.envelope.hs_max = 4.0, s.envelope.hs_step = 0.5;
  s.envelope.realisations_first = 2, s.envelope.realisations_max = 2;
  Criterion c;
  c.metric = "top_tension_max", c.statistic = Statistic::max, c.limit = 2.2;
  s.envelope.criteria = {c};
  s.rules = {{c, {2.2}, [](const study::RunRow& r) { return r.metrics.top_tension_max; }}};
  // Tp 8: |Hs - 2| + 1, failing at 0.5 and passing at 1 to 3 (a resonance left behind); Tp 9: Hs, monotone.
  const SeaStateRun run = [](const SeaStateQuery& q, const study::RunSpec&, const std::atomic<bool>&) {
    study::RunRow row;
    row.status = static_cast<std::int32_t>(study::RunState::ok);
    row.metrics.top_tension_max = q.tp_index == 0 ? std::abs(q.hs - 2.0) + 1.0 : q.hs;
    return row;
  };
  s.full_grid = true;
  const study::MpiSession serial;
  const auto grid = search(serial, s, run);
  CHECK(grid.cells[0].non_monotone);
  CHECK(std::isnan(grid.cells[0].last_pass));  // the first level fails: no limit is claimed above it
  CHECK(grid.cells[0].first_fail == 0.5);
  CHECK_FALSE(grid.cells[1].non_monotone);
  CHECK(grid.cells[1].last_pass == 2.0);
  // Bisection sees only what it evaluates: here 2, 3 and 3.5 m, where |Hs - 2| + 1 rises, so the dip
  // below 1 m goes unseen (the grid is what finds it).
  s.full_grid = false;
  const auto found = search(serial, s, run);
  CHECK_FALSE(found.cells[0].non_monotone);
  CHECK(found.cells[0].last_pass == 3.0);
  CHECK_FALSE(found.cells[1].non_monotone);
  CHECK(found.cells[1].last_pass == 2.0);
  // A mean that falls clearly (disjoint intervals) between two evaluated levels is seen: 2.1 at 2 m, 1.0
  // at 3 m, each +-1 % over two realisations (Student t interval +-6.3 %).
  Criterion mean = c;
  mean.statistic = Statistic::mean, mean.limit = 2.5;
  s.envelope.criteria = {mean};
  s.rules = {{mean, {2.5}, [](const study::RunRow& r) { return r.metrics.top_tension_max; }}};
  const SeaStateRun dip = [](const SeaStateQuery& q, const study::RunSpec& spec, const std::atomic<bool>&) {
    study::RunRow row;
    row.status = static_cast<std::int32_t>(study::RunState::ok);
    const double v = q.tp_index == 0 ? (q.hs < 2.5 ? 2.1 : q.hs < 3.25 ? 1.0 : 3.0) : q.hs;
    row.metrics.top_tension_max = v * (spec.realisation == 0 ? 1.01 : 0.99);
    return row;
  };
  const auto seen = search(serial, s, dip);
  CHECK(seen.cells[0].non_monotone);
  CHECK_FALSE(seen.cells[1].non_monotone);
}

TEST_CASE("a limit beyond the range is reported as at least hs_max, one below as none",
          "[envelope][search]") {
  SearchSettings s;
  s.envelope.tp = {8.0};
  s.envelope.headings = {0.0};
  s.envelope.hs_min = 1.0, s.envelope.hs_max = 2.0, s.envelope.hs_step = 0.25;
  s.envelope.realisations_first = 2, s.envelope.realisations_max = 2;
  s.designs = 2;
  Criterion c;
  c.metric = "top_tension_max", c.statistic = Statistic::max, c.limit = 1.0;
  s.envelope.criteria = {c};
  s.rules = {{c, {10.0, 0.5}, [](const study::RunRow& r) { return r.metrics.top_tension_max; }}};
  const SeaStateRun run = [](const SeaStateQuery& q, const study::RunSpec&, const std::atomic<bool>&) {
    study::RunRow row;
    row.status = static_cast<std::int32_t>(study::RunState::ok);
    row.metrics.top_tension_max = q.hs;
    return row;
  };
  const study::MpiSession serial;
  const auto result = search(serial, s, run);
  CHECK(result.cells[0].last_pass == 2.0);
  CHECK(std::isnan(result.cells[0].first_fail));
  CHECK(result.cells[0].governing == -1);
  CHECK(std::isnan(result.cells[1].last_pass));
  CHECK(result.cells[1].first_fail == 1.0);
  CHECK(result.cells[1].governing == 0);
}
