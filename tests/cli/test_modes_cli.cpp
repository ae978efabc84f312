// SPDX-License-Identifier: MIT
// `seacable modes`: input errors exit 2 and write nothing; a good model prints its modes and writes them.
#include <catch2/catch.hpp>

#include "cli_test_support.hpp"

using namespace cli_test;

TEST_CASE("modes: a bad model or band is an input error that writes nothing", "[cli]") {
  ScratchDirectory scratch;
  const auto out = scratch.path / "modes.h5";
  const auto bad = run("modes " + data("bad/line_cannot_reach.toml") + " -o '" + out.string() + "'", scratch);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err, Catch::Contains("lines[0].length = 40"));
  const auto band = run("modes '" + std::string(SEACABLE_SOURCE_DIR) +
                            "/studies/quickstart.toml' --band 0.5 0.1 -o '" + out.string() + "'",
                        scratch);
  CHECK(band.status == 2);
  CHECK_THAT(band.err, Catch::Contains("--band needs 0 <= FMIN < FMAX"));
  CHECK(
      run("modes '" + std::string(SEACABLE_SOURCE_DIR) + "/studies/quickstart.toml' -n 3 --band 0 1", scratch)
          .status == 2);  // one selection or the other
  CHECK(scratch.entries() == 0);
}

TEST_CASE("modes: a band selects the modes in it, numbered in the whole spectrum", "[cli]") {
  ScratchDirectory scratch;
  const auto o =
      run("modes '" + std::string(SEACABLE_SOURCE_DIR) + "/studies/quickstart.toml' --band 0.1 0.5", scratch);
  CHECK(o.status == 0);
  // quickstart's lowest modes: a pendulum pair at 0.031 Hz, then a transverse pair at 0.353 Hz (modes 3, 4)
  // and the axial mode at 0.549 Hz, outside the band.
  CHECK_THAT(o.out, Catch::Contains("2 modes"));
  CHECK_THAT(o.out, Catch::Contains("     3       0.353"));
  CHECK_THAT(o.out, Catch::Contains("     4       0.353"));
}
