// SPDX-License-Identifier: MIT
// The search on a real cable case (tests/data/good/envelope_small.toml): the same limit as a brute-force
// grid of every Hs level with the same realisations and seas, for at most 30 % of the grid's runs; and the
// seas of a cell are the same at every Hs (common random numbers).
#include <catch2/catch.hpp>
#include <set>

#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/load_study.hpp"

using namespace seacable;

TEST_CASE("on a real lift the search agrees with a brute-force Hs grid for under 30 % of its runs",
          "[envelope][cable][slow]") {
  const auto input = io::load_study(std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml");
  REQUIRE(input.envelope);
  const study::Plan plan(input.study);
  auto settings = io::envelope_settings(input, plan);
  REQUIRE(settings.rules.size() == 3);
  // 0.2 x the wire's mbl as written in the file (1.5e6 N): the `of` path resolved.
  CHECK(settings.rules[0].limits.at(0) == Approx(0.2 * 1.5e6));
  const study::MpiSession serial;
  study::ExecutorOptions options;
  options.threads = 2;
  const auto run = io::envelope_run_function(input, plan);
  const auto found = envelope::search(serial, settings, run, options);
  settings.full_grid = true;
  const auto grid = envelope::search(serial, settings, run, options);
  REQUIRE(found.cells.size() == 1);
  const auto& a = found.cells[0];
  const auto& b = grid.cells[0];
  INFO("search [" << a.last_pass << ", " << a.first_fail << "] by " << a.governing << " in " << found.runs
                  << " runs; grid [" << b.last_pass << ", " << b.first_fail << "] by " << b.governing
                  << " in " << grid.runs << " runs");
  // The limit is inside the range, so that the comparison means something.
  REQUIRE(std::isfinite(b.last_pass));
  REQUIRE(std::isfinite(b.first_fail));
  CHECK(a.last_pass == b.last_pass);
  CHECK(a.first_fail == b.first_fail);
  CHECK(a.governing == b.governing);
  CHECK_FALSE(b.non_monotone);
  CHECK(static_cast<double>(found.runs) <= 0.3 * static_cast<double>(grid.runs));
  // Common random numbers: realisation r of the cell has the same sea at every Hs level.
  for (std::size_t r = 0; r < 4; ++r) {
    std::set<std::uint64_t> seeds;
    for (const auto& st : grid.sea_states)
      seeds.insert(st.runs.at(r).sea_seed);
    CHECK(seeds.size() == 1);
  }
  for (const auto& st : grid.sea_states)
    CHECK(st.runs_failed == 0);
}
