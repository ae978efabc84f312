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

#include "../io/hdf5_test_support.hpp"
#include "cli_test_support.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"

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
  REQUIRE(fs::exists(result));
  CHECK_FALSE(fs::exists(scratch.path / "quick.h5.partial"));
  CHECK_THAT(o.out, Catch::Contains("results: ") && Catch::Contains("explicit time step limit"));
  // Opened with the HDF5 C API, against docs/results-format.md ("What seacable info FILE -o NAME.h5
  // writes") and the study file: quickstart.toml has one line, "lift_wire", of 25 segments.
  using namespace seacable_test;
  const Id file = open_file(result);
  CHECK(read_string_attribute(file, "format") == "seacable-results");
  CHECK(read_int64_attribute(file, "format_version") == 1);
  CHECK(has_attribute(file, "end_time_utc"));  // written at commit only
  const Id model(H5Gopen2(file, "model", H5P_DEFAULT), H5Gclose);
  CHECK(read_double_attribute(model, "explicit_step_limit") > 0.0);
  const Id lines = open_dataset(file, "/model/lines");
  CHECK(dims_of(lines) == std::vector<hsize_t>{1});
  // One field read by name from the compound table.
  const Id segments_type(H5Tcreate(H5T_COMPOUND, sizeof(std::int64_t)), H5Tclose);
  H5Tinsert(segments_type, "segments", 0, H5T_NATIVE_INT64);
  std::int64_t segments = 0;
  REQUIRE(H5Dread(lines, segments_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, &segments) >= 0);
  CHECK(segments == 25);
}

TEST_CASE("simulate writes a run that fails, with its status, message and series up to the failure",
          "[cli]") {
  // The small lift with an explicit step 5 times its stable limit (3 m segments, axial wave 1477 m/s:
  // 2.0 ms): input validation accepts any step shorter than the run, and the run diverges within its first
  // second. Halving the failing step cannot save it (the state is already blowing up), so the run fails.
  ScratchDirectory scratch;
  std::string text = slurp(fs::path(SEACABLE_TEST_DATA) / "good" / "minimal_lift.toml");
  const std::string duration = "duration = 100.0";
  text.replace(text.find(duration), duration.size(),
               "duration = 5.0\ntime_step = 0.01\nintegrator = \"explicit\"\noutput_interval = 0.01");
  const auto input = scratch.path / "unstable.toml";
  std::ofstream(input) << text;
  const auto output = scratch.path / "unstable.h5";
  const auto o = run("simulate '" + input.string() + "' -o '" + output.string() + "'", scratch);
  INFO(o.out << o.err);
  CHECK(o.status == 1);  // the run failed (exit_failure), its input was valid
  CHECK(o.out.find("run FAILED") != std::string::npos);
  REQUIRE(fs::exists(output));  // under its final name: the file is complete
  CHECK_FALSE(fs::exists(fs::path(output.string() + ".partial")));
  const auto f = seacable::io::hdf5::File::open(output, seacable::io::hdf5::File::Access::read_only);
  const auto group = f.open_group("run");
  CHECK(group.string_attribute("status") == "diverged");
  const std::string message = group.string_attribute("message");
  CHECK(message.find("explicit step diverged") != std::string::npos);
  CHECK(message.find(" at t = ") != std::string::npos);
  // The failing step was retried at dt / 2, dt / 4, ... dt / 256 first: 8 splits at least.
  CHECK(group.int_attribute("split_steps") >= 8);
  // The series stops at the failure: sample 0 (statics) and some steps, fewer than the 501 of a full run.
  const auto samples = group.open_group("time_series").open_dataset("time").dims();
  REQUIRE(samples.size() == 1);
  CHECK(samples[0] >= 1);
  CHECK(samples[0] < 501);
}
