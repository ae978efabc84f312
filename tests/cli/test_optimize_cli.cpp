// SPDX-License-Identifier: MIT
// `seacable optimize` as a user meets it: the plan on --dry-run, input errors with status 2 and nothing
// written, the table at the end and from `info`, and a killed or stopped optimisation resumed to the same
// history, bit for bit.
#include <sys/wait.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include "cli_test_support.hpp"
#include "seacable/io/envelope_journal.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"

namespace fs = std::filesystem;
using namespace cli_test;

namespace {

/// The shipped compensator optimisation made small: 20 s records after a 5 s ramp, 4 evaluations per start.
fs::path small_study(const fs::path& directory, const std::string& extra_replace = "") {
  auto text = slurp(fs::path(SEACABLE_SOURCE_DIR) / "studies/optimize_compensator.toml");
  text.replace(text.find("duration = 60.0"), 15, "duration = 20.0");
  text.replace(text.find("ramp = 20.0"), 11, "ramp = 5.0");
  text.replace(text.find("max_evaluations = 6"), 19, "max_evaluations = 4");
  text.replace(text.find("rao_file = \"data/"), 17,
               "rao_file = \"" + std::string(SEACABLE_SOURCE_DIR) + "/studies/data/");
  if (!extra_replace.empty()) text.replace(text.find("LN_COBYLA"), 9, extra_replace);
  const auto file = directory / "small.toml";
  std::ofstream(file) << text;
  return file;
}

/// Every evaluated design and objective of a results file, in order.
std::vector<double> history_of(const fs::path& file) {
  const auto f = seacable::io::hdf5::File::open(file, seacable::io::hdf5::File::Access::read_only);
  const auto g = f.open_group("optimization");
  const auto x = g.open_row_matrix("history_x");
  auto values = x.read(0, x.rows());
  const auto v = g.open_row_matrix("validation_x");
  const auto more = v.read(0, v.rows());
  values.insert(values.end(), more.begin(), more.end());
  return values;
}

}  // namespace

TEST_CASE("optimize: the plan on --dry-run, status 2 on bad input with nothing written", "[cli][optimize]") {
  ScratchDirectory scratch;
  const auto study = small_study(scratch.path);
  const auto plan = run("optimize '" + study.string() + "' --dry-run", scratch);
  CHECK(plan.status == 0);
  CHECK_THAT(plan.out, Catch::Contains("LN_COBYLA over 3 variables"));
  CHECK_THAT(plan.out, Catch::Contains("constraint a: P(end_stop) <= 0.01"));
  const auto bad = small_study(scratch.path, "LN_BOBYQA");  // takes no constraints
  const auto out = scratch.path / "bad.h5";
  const auto o = run("optimize '" + bad.string() + "' -o '" + out.string() + "'", scratch);
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("small.toml:") && Catch::Contains("optimize.algorithm") &&
                        Catch::Contains("takes no constraints"));
  CHECK_FALSE(fs::exists(out));
}

TEST_CASE("optimize: killed at any moment it resumes to the same history and info prints its table",
          "[cli][optimize][slow]") {
  ScratchDirectory scratch;
  const auto study = small_study(scratch.path);
  const auto reference = scratch.path / "reference.h5";
  const auto first =
      run("optimize '" + study.string() + "' -q --threads 2 -o '" + reference.string() + "'", scratch);
  INFO(first.out << first.err);
  REQUIRE(first.status == 0);
  CHECK_THAT(first.out, Catch::Contains("best overall"));
  CHECK_THAT(run("info '" + reference.string() + "'", scratch).out,
             Catch::Contains("objective(validation)") && Catch::Contains("best overall"));
  const auto out = scratch.path / "killed.h5";
  const auto log = scratch.path / "log.txt";
  const std::vector<std::string> args{"optimize", study.string(), "--resume",  "-q", "--threads",
                                      "1",        "-o",           out.string()};
  // Each kill once the journal has grown since the last (as the envelope's test: fixed delays miss).
  const auto journal = seacable::io::EnvelopeJournal::path_for(out);
  const auto journal_size = [&] { return fs::exists(journal) ? fs::file_size(journal) : std::uintmax_t{0}; };
  int kills = 0;
  std::uintmax_t journalled = 0;
  for (int attempt = 0; attempt < 2 && !fs::exists(out); ++attempt) {
    const pid_t pid = spawn(args, log);
    for (int i = 0; i < 6000 && journal_size() <= journalled && !fs::exists(out); ++i)  // 60 s at most
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (::kill(pid, SIGKILL) == 0) ++kills;
    wait_status(pid);
    journalled = journal_size();
  }
  CHECK(kills == 2);
  REQUIRE_FALSE(fs::exists(out));
  const auto finish =
      run("optimize '" + study.string() + "' --resume --threads 2 -o '" + out.string() + "'", scratch);
  INFO(slurp(log) << finish.out << finish.err);
  REQUIRE(finish.status == 0);
  CHECK_THAT(finish.out, Catch::Contains("resuming: "));
  CHECK(history_of(out) == history_of(reference));
  CHECK_FALSE(fs::exists(journal));
}

TEST_CASE("optimize: SIGTERM stops with status 1, and --resume completes it", "[cli][optimize][slow]") {
  ScratchDirectory scratch;
  const auto study = small_study(scratch.path);
  const auto out = scratch.path / "stopped.h5";
  const auto log = scratch.path / "log.txt";
  const pid_t pid = spawn({"optimize", study.string(), "--threads", "1", "-o", out.string()}, log);
  for (int i = 0; i < 3000 && slurp(log).find("round 1:") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  const int status = wait_status(pid);
  REQUIRE_FALSE(fs::exists(out));
  CHECK(status == 1);
  CHECK_THAT(slurp(log), Catch::Contains("--resume"));
  const auto o = run("optimize '" + study.string() + "' -q --resume -o '" + out.string() + "'", scratch);
  REQUIRE(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("resuming: "));
  CHECK_THAT(o.out, Catch::Contains("best overall"));
}

// [slow]: it runs the shipped buoy optimisation through the program twice (a reference, then killed and
// resumed): 17 s under the sanitizers, the longest case of their stage, a few seconds in Release.
TEST_CASE("optimize: discrete cases resume to the same history, and the table gives each case's best",
          "[cli][optimize][slow]") {
  // The shipped seed-001 buoy study (three cases: one, two and three buoys), 8 evaluations per start.
  ScratchDirectory scratch;
  auto text = slurp(fs::path(SEACABLE_SOURCE_DIR) / "studies/optimize_buoys.toml");
  text.replace(text.find("max_evaluations = 40"), 20, "max_evaluations = 8");
  const auto study = scratch.path / "buoys.toml";
  std::ofstream(study) << text;
  const auto reference = scratch.path / "reference.h5";
  const auto first =
      run("optimize '" + study.string() + "' -q --threads 2 -o '" + reference.string() + "'", scratch);
  INFO(first.out << first.err);
  REQUIRE(first.status == 0);
  CHECK_THAT(first.out, Catch::Contains("best of design 0 (case \"one buoy\")") &&
                            Catch::Contains("best of design 2 (case \"three light buoys\")"));
  CHECK_THAT(run("info '" + reference.string() + "'", scratch).out,
             Catch::Contains("best of design 1 (case \"two buoys\")"));
  // Killed once its journal has rows, then resumed: the same history, bit for bit.
  const auto out = scratch.path / "killed.h5";
  const auto log = scratch.path / "log.txt";
  const auto journal = seacable::io::EnvelopeJournal::path_for(out);
  const pid_t pid =
      spawn({"optimize", study.string(), "--resume", "-q", "--threads", "1", "-o", out.string()}, log);
  for (int i = 0; i < 6000 && !(fs::exists(journal) && fs::file_size(journal) > 0) && !fs::exists(out); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  ::kill(pid, SIGKILL);
  wait_status(pid);
  const auto finish =
      run("optimize '" + study.string() + "' --resume --threads 2 -o '" + out.string() + "'", scratch);
  INFO(slurp(log) << finish.out << finish.err);
  REQUIRE(finish.status == 0);
  CHECK_THAT(finish.out, Catch::Contains("resuming: "));
  CHECK(history_of(out) == history_of(reference));
}
