// SPDX-License-Identifier: MIT
// `seacable envelope` as a user meets it: the plan on --dry-run, input errors with status 2 and nothing
// written, and the table at the end and from `info`.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using namespace cli_test;

TEST_CASE("envelope: the plan on --dry-run, status 2 on bad input with nothing written", "[cli][envelope]") {
  ScratchDirectory scratch;
  const auto dry = run("envelope " + data("good/envelope_small.toml") + " --dry-run", scratch);
  CHECK(dry.status == 0);
  CHECK_THAT(dry.out, Catch::Contains("1 design variants x 1 headings x 1 peak periods = 1 cells"));
  CHECK_THAT(dry.out, Catch::Contains("25 levels"));
  CHECK_THAT(dry.out, Catch::Contains("5 sea states per cell (bisection)"));
  CHECK_THAT(dry.out, Catch::Contains("criterion a: top_tension_max mpm <= 0.2 x line_types[wire_47mm].mbl"));
  CHECK(scratch.entries() == 0);

  // A study without [envelope] has nothing to search.
  const auto none =
      run("envelope " + data("good/study_small.toml") + " -o '" + (scratch.path / "e.h5").string() + "'",
          scratch);
  CHECK(none.status == 2);
  CHECK_THAT(none.err, Catch::Contains("expected an [envelope] table"));

  std::ifstream in(std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string bad = text.str();
  bad.replace(bad.find("statistic = \"percentile\""), 24, "statistic = \"percentil\"");
  const auto file = scratch.path / "bad.toml";
  std::ofstream(file) << bad;
  const auto o =
      run("envelope '" + file.string() + "' -o '" + (scratch.path / "e.h5").string() + "'", scratch);
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("bad.toml:"));
  CHECK_THAT(o.err, Catch::Contains("envelope.criteria[1].statistic"));
  CHECK_FALSE(fs::exists(scratch.path / "e.h5"));
  CHECK_FALSE(fs::exists(scratch.path / "e.h5.partial"));
}

TEST_CASE("envelope: the Tp x heading table at the end and from info", "[cli][envelope]") {
  ScratchDirectory scratch;
  const auto output = (scratch.path / "env.h5").string();
  const auto o =
      run("envelope " + data("good/envelope_small.toml") + " -q --threads 2 -o '" + output + "'", scratch);
  REQUIRE(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("Tp s \\ heading deg"));
  CHECK_THAT(o.out, Catch::Contains("governing criterion"));
  CHECK(fs::exists(output));
  const auto info = run("info '" + output + "'", scratch);
  CHECK(info.status == 0);
  // The same table: everything the search printed from "envelope" on.
  CHECK(info.out ==
        o.out.substr(o.out.find("envelope \""), o.out.find("results: ") - o.out.find("envelope \"")));
  // The limit of the cable test's brute-force comparison (tests/envelope/test_envelope_cable.cpp): 4.25 m,
  // governed by the payload's speed (c).
  CHECK_THAT(info.out, Catch::Contains("4.25 c"));
}
