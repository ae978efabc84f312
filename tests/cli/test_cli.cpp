// SPDX-License-Identifier: MIT
// The seacable executable as a user meets it: exit statuses, messages on stderr, nothing written on error.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "cli_test_support.hpp"

namespace fs = std::filesystem;
using namespace cli_test;

TEST_CASE("--help and --version answer with status 0", "[cli]") {
  ScratchDirectory scratch;
  const auto help = run("--help", scratch);
  CHECK(help.status == 0);
  CHECK_THAT(help.out, Catch::Contains("validate") && Catch::Contains("info"));
  const auto version = run("--version", scratch);
  CHECK(version.status == 0);
  CHECK_THAT(version.out, Catch::StartsWith("seacable 0."));
}

TEST_CASE("validate: 0 when every file is valid, 2 and the faults on stderr otherwise", "[cli]") {
  ScratchDirectory scratch;
  const auto good =
      run("validate " + data("good/minimal_lift.toml") + " " + data("good/every_key.toml"), scratch);
  CHECK(good.status == 0);
  CHECK(good.err.empty());
  const auto bad =
      run("validate " + data("good/minimal_lift.toml") + " " + data("bad/negative_segments.toml"), scratch);
  CHECK(bad.status == 2);
  CHECK_THAT(bad.err,
             Catch::Contains("negative_segments.toml:31: lines[0].segments = -3: expected an integer"));
  CHECK_THAT(bad.out, Catch::Contains("minimal_lift.toml: valid"));
}

TEST_CASE("a command-line mistake is an input error: status 2", "[cli]") {
  ScratchDirectory scratch;
  CHECK(run("", scratch).status == 2);
  CHECK(run("frobnicate", scratch).status == 2);
  CHECK(run("validate", scratch).status == 2);
  CHECK(run("info --no-such-flag", scratch).status == 2);
}

TEST_CASE("an input error writes nothing, not even a partial results file", "[cli]") {
  ScratchDirectory scratch;
  const auto result = scratch.path / "out.h5";
  const auto o = run("info " + data("bad/line_cannot_reach.toml") + " -o '" + result.string() + "'", scratch);
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("lines[0].length = 40"));
  CHECK(scratch.entries() == 0);
}

TEST_CASE("info -o writes a complete results file under its final name only", "[cli]") {
  ScratchDirectory scratch;
  const auto result = scratch.path / "quick.h5";
  const auto o = run(
      "info '" + std::string(SEACABLE_SOURCE_DIR) + "/studies/quickstart.toml' -o '" + result.string() + "'",
      scratch);
  CHECK(o.status == 0);
  CHECK(fs::exists(result));
  CHECK_FALSE(fs::exists(scratch.path / "quick.h5.partial"));
  CHECK_THAT(o.out, Catch::Contains("results: ") && Catch::Contains("explicit time step limit"));
}
