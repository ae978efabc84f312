// SPDX-License-Identifier: MIT
// `seacable envelope` as a user meets it: the plan on --dry-run, input errors with status 2 and nothing
// written, the table at the end and from `info`, and a killed or stopped search resumed to the same table.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>

#include "cli_test_support.hpp"
#include "seacable/io/envelope_journal.hpp"

extern char** environ;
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

  // An alpha table whose rows end before the operation's reference period (4 h + 4 h): no alpha for it.
  std::string alpha = text.str();
  alpha.replace(alpha.find("../../../studies/data/"), 22,
                std::string(SEACABLE_SOURCE_DIR) + "/studies/data/");
  alpha +=
      "\n[envelope.alpha]\noperation_hours = 4.0\nhs_bands = [1.0]\n[[envelope.alpha.rows]]\n"
      "below_hours = 6.0\nalpha = [0.7]\n";
  std::ofstream(scratch.path / "alpha.toml") << alpha;
  const auto a = run("envelope '" + (scratch.path / "alpha.toml").string() + "' -o '" +
                         (scratch.path / "e.h5").string() + "'",
                     scratch);
  CHECK(a.status == 2);
  CHECK_THAT(a.err, Catch::Contains(
                        "alpha.toml:" + std::to_string(std::count(alpha.begin(), alpha.end(), '\n') - 4) +
                        ": envelope.alpha.operation_hours = 4: expected a reference period T_R"));
  CHECK_FALSE(fs::exists(scratch.path / "e.h5"));
}

TEST_CASE("envelope: the Tp x heading table at the end and from info", "[cli][envelope][slow]") {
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
  const auto csv = run("info --csv '" + output + "'", scratch);
  CHECK(csv.status == 0);
  CHECK_THAT(csv.out,
             Catch::StartsWith(
                 "cell,design,tp,heading_deg,limit_hs,last_pass,first_fail,alpha,forecast_hs,governing"));
  CHECK_THAT(csv.out,
             Catch::Contains("\n0,0,10,90,4.25,4.25,4.5,,,\"payload_max_velocity mpm <= 2\",1,0,4,28\n"));
}

namespace {

/// The small envelope with a longer record (about 0.15 s per run on one thread), its RAO file by
/// absolute path so that the copy runs from the scratch directory.
fs::path slow_envelope(const fs::path& directory) {
  std::ifstream in(std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml");
  std::stringstream s;
  s << in.rdbuf();
  std::string text = s.str();
  const std::string rao = "\"../../../studies/data/generic_ocv_rao.csv\"";
  text.replace(text.find(rao), rao.size(),
               "\"" + std::string(SEACABLE_SOURCE_DIR) + "/studies/data/generic_ocv_rao.csv\"");
  // 1200 s records: about 4.5 s for the whole search on one idle core here (300 s took 1.1 s, so the
  // kill loop below, 2.5 s in all, let it finish before the kills it needs when the machine was idle).
  text.replace(text.find("duration = 100.0"), 16, "duration = 1200.0");
  const auto file = directory / "slow.toml";
  std::ofstream(file) << text;
  return file;
}

/// `info`'s table without the file's name.
std::string table_of(const fs::path& file, const ScratchDirectory& scratch) {
  auto text = run("info '" + file.string() + "'", scratch).out;
  const auto at = text.find(file.string());
  if (at != std::string::npos) text.erase(at, file.string().size());
  return text;
}

}  // namespace

TEST_CASE("envelope: forecast limits, a heading distribution and the windows by month in the table",
          "[cli][envelope]") {
  ScratchDirectory scratch;
  std::ifstream in(std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml");
  std::stringstream text;
  text << in.rdbuf();
  std::string study = text.str();
  const std::string shipped = std::string(SEACABLE_SOURCE_DIR) + "/studies/data/";
  study.replace(study.find("../../../studies/data/"), 22, shipped);
  study +=
      "\n[envelope.workability]\nscatter = [[1.0, 10.0, 0.25], [4.25, 10.0, 0.25], [4.5, 10.0, 0.5]]\n"
      "heading_distribution = [[90.0, 0.6], [0.0, 0.4]]\nhindcast = \"" +
      shipped +
      "hindcast_synthetic.csv\"\noperation_hours = 6.0\ncontingency_hours = 3.0\n"
      "\n[envelope.alpha]\noperation_hours = 6.0\ncontingency_hours = 3.0\nhs_bands = [1.0, 2.0, 4.0]\n"
      "[[envelope.alpha.rows]]\nbelow_hours = 12.0\nalpha = [0.68, 0.76, 0.80]\n";
  std::ofstream(scratch.path / "site.toml") << study;
  const auto output = (scratch.path / "env.h5").string();
  const auto o = run(
      "envelope '" + (scratch.path / "site.toml").string() + "' -q --threads 2 -o '" + output + "'", scratch);
  REQUIRE(o.status == 0);
  // The limit at Tp 10 s, 90 deg is 4.25 m (the table test above); T_R = 9 h and 4.25 m in the band
  // above 4 m give alpha 0.80, so OP_WF = 3.40 m.
  CHECK_THAT(o.out, Catch::Contains("4.25 c"));
  CHECK_THAT(o.out, Catch::Contains("forecast limit OP_WF = alpha x OP_LIM [m] (DNV-ST-N001, T_R = 9 h"));
  CHECK_THAT(o.out, Catch::Contains("3.40 (0.80)"));
  // One envelope heading holds for every heading of the distribution (limit_for_heading): the rows at
  // 1.0 and 4.25 m are inside, the one at 4.5 m is not, so 0.25 + 0.25 of the time by hand.
  CHECK_THAT(o.out,
             Catch::Contains("workable at the site (scatter diagram, 2 wave headings by their distribution): "
                             "50.0 % of the time"));
  // The synthetic hindcast runs from January to March: all start times first, then each month.
  CHECK_THAT(o.out, Catch::Contains("weather windows by month of the start"));
  CHECK_THAT(o.out, Catch::Contains("  month  starts  window %  mean h   P90 h"));
  for (const char* month : {"\n    all ", "\n    Jan ", "\n    Feb ", "\n    Mar "})
    CHECK_THAT(o.out, Catch::Contains(month));
  CHECK_THAT(o.out, !Catch::Contains("\n    Apr "));
  const auto csv = run("info --csv '" + output + "'", scratch);
  CHECK_THAT(csv.out, Catch::Contains("\n0,0,10,90,4.25,4.25,4.5,0.8,3.4,\"payload_max_velocity mpm <= 2\""));
}

TEST_CASE("envelope: a search killed at any moment resumes to the same table", "[cli][envelope][slow]") {
  ScratchDirectory scratch;
  const auto study = slow_envelope(scratch.path);
  const auto reference = scratch.path / "reference.h5";
  REQUIRE(run("envelope '" + study.string() + "' -q --threads 2 -o '" + reference.string() + "'", scratch)
              .status == 0);
  const auto out = scratch.path / "killed.h5";
  const auto log = scratch.path / "log.txt";
  const std::vector<std::string> args{"envelope", study.string(), "--resume",  "-q", "--threads",
                                      "1",        "-o",           out.string()};
  // The first kill comes at start-up; the next ones each once the journal has grown since the last kill,
  // so that every kill lands in the middle of a search that has made progress. Fixed delays either found
  // no journal yet (a loaded machine) or the search already finished (an idle one).
  const auto journal = seacable::io::EnvelopeJournal::path_for(out);
  const auto journal_size = [&] { return fs::exists(journal) ? fs::file_size(journal) : std::uintmax_t{0}; };
  int kills = 0;
  std::uintmax_t journalled = 0;
  for (int attempt = 0; attempt < 3 && !fs::exists(out); ++attempt) {
    const pid_t pid = spawn(args, log);
    if (attempt == 0)
      std::this_thread::sleep_for(std::chrono::milliseconds(30));
    else
      for (int i = 0; i < 6000 && journal_size() <= journalled && !fs::exists(out); ++i)  // 60 s at most
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (::kill(pid, SIGKILL) == 0) ++kills;
    wait_status(pid);
    journalled = journal_size();
  }
  CHECK(kills == 3);
  REQUIRE_FALSE(fs::exists(out));
  CHECK(fs::exists(seacable::io::EnvelopeJournal::path_for(out)));
  const auto finish =
      run("envelope '" + study.string() + "' --resume --threads 2 -o '" + out.string() + "'", scratch);
  INFO(slurp(log) << finish.out << finish.err);
  REQUIRE(finish.status == 0);
  CHECK_THAT(finish.out, Catch::Contains("resuming: "));
  CHECK(table_of(out, scratch) == table_of(reference, scratch));
  CHECK_FALSE(fs::exists(seacable::io::EnvelopeJournal::path_for(out)));
  // Resumed once more: complete already, the table again.
  const auto again = run("envelope '" + study.string() + "' --resume -o '" + out.string() + "'", scratch);
  CHECK(again.status == 0);
  CHECK_THAT(again.out, Catch::Contains("complete already"));
}

TEST_CASE("envelope: SIGTERM stops the search with status 1, and --resume completes it",
          "[cli][envelope][slow]") {
  ScratchDirectory scratch;
  const auto study = slow_envelope(scratch.path);
  const auto out = scratch.path / "stopped.h5";
  const auto log = scratch.path / "log.txt";
  const pid_t pid = spawn({"envelope", study.string(), "--threads", "1", "-o", out.string()}, log);
  // The signal comes once the first round is reported, so that some rows are in the journal.
  for (int i = 0; i < 3000 && slurp(log).find("round 1:") == std::string::npos; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  const int status = wait_status(pid);
  REQUIRE_FALSE(fs::exists(out));
  CHECK(status == 1);
  CHECK_THAT(slurp(log), Catch::Contains("--resume"));
  const auto o = run("envelope '" + study.string() + "' -q --resume -o '" + out.string() + "'", scratch);
  REQUIRE(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("resuming: "));
  CHECK_THAT(o.out, Catch::Contains("Tp s \\ heading deg"));
}
