// SPDX-License-Identifier: MIT
// `seacable run` end to end: the same run table on any number of ranks and threads, a study killed at any
// moment and resumed ends with the tables of an uninterrupted one, SIGTERM stops cleanly, input errors
// write nothing.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <chrono>
#include <cstring>
#include <thread>

#include "cli_test_support.hpp"
#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/hdf5/group.hpp"
#include "seacable/io/study_results.hpp"

namespace fs = std::filesystem;
using namespace cli_test;
using namespace seacable;

namespace {

/// The small test study, copied into `dir` with its RAO file path made absolute and `duration` set.
fs::path study_copy(const fs::path& dir, const std::string& duration) {
  std::string text = slurp(fs::path(SEACABLE_TEST_DATA) / "good" / "study_small.toml");
  const std::string rao = "../../../studies/data/generic_ocv_rao.csv";
  text.replace(text.find(rao), rao.size(),
               std::string(SEACABLE_SOURCE_DIR) + "/studies/data/generic_ocv_rao.csv");
  const std::string d = "duration = 120.0";
  text.replace(text.find(d), d.size(), "duration = " + duration);
  const auto path = dir / "study.toml";
  std::ofstream(path) << text;
  return path;
}

/// The run table with wall times zeroed (the one column that rightly differs between runs).
std::vector<study::RunRow> run_table(const fs::path& file) {
  const auto f = io::hdf5::File::open(file, io::hdf5::File::Access::read_only);
  auto rows = f.open_group("study").open_row_table("runs", io::run_row_type()).read_all();
  for (auto& r : rows)
    r.wall_time = 0.0;
  return rows;
}

std::vector<io::StatisticsRow> statistics(const fs::path& file, const std::string& metric) {
  const auto f = io::hdf5::File::open(file, io::hdf5::File::Access::read_only);
  return f.open_group("study")
      .open_group("statistics")
      .open_group(metric)
      .open_row_table("summary", io::statistics_row_type())
      .read_all();
}

bool same_bytes(const auto& a, const auto& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(a[0])) == 0;
}

std::string mpirun(int ranks) {
  // Open MPI refuses root without these; --oversubscribe lets 3 ranks share 2 cores.
  return std::string(
             "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 "
             "OMPI_MCA_rmaps_base_oversubscribe=1 ") +
         SEACABLE_MPIEXEC + " -np " + std::to_string(ranks) + " '" + SEACABLE_EXECUTABLE + "' ";
}

Outcome run_shell(const std::string& command, const ScratchDirectory& scratch) {
  const auto out = scratch.path / "stdout.txt", err = scratch.path / "stderr.txt";
  const int raw = std::system((command + " > '" + out.string() + "' 2> '" + err.string() + "'").c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

}  // namespace

TEST_CASE("the run table is identical on 1x1, 1x2, 2x1 and 3 ranks", "[cli][study][slow]") {
  ScratchDirectory scratch;
  const auto study = study_copy(scratch.path, "120.0");
  const auto reference = scratch.path / "1x1.h5";
  REQUIRE(
      run("run '" + study.string() + "' -q --threads 1 -o '" + reference.string() + "'", scratch).status ==
      0);
  const auto expected = run_table(reference);
  REQUIRE(expected.size() == 24);
  for (const auto& r : expected)
    REQUIRE(r.status == static_cast<std::int32_t>(study::RunState::ok));
  const auto threads = scratch.path / "1x2.h5";
  REQUIRE(run("run '" + study.string() + "' -q --threads 2 -o '" + threads.string() + "'", scratch).status ==
          0);
  CHECK(same_bytes(run_table(threads), expected));
  CHECK(same_bytes(statistics(threads, "top_tension_max"), statistics(reference, "top_tension_max")));
  if (std::string(SEACABLE_MPIEXEC).empty()) {
    WARN("built without MPI: the rank variants are not tested");
    return;
  }
  for (const auto& [ranks, threads_per_rank] : {std::pair{2, 1}, std::pair{3, 1}}) {
    const auto file = scratch.path / (std::to_string(ranks) + "x" + std::to_string(threads_per_rank) + ".h5");
    const auto o = run_shell(mpirun(ranks) + "run '" + study.string() + "' -q --threads " +
                                 std::to_string(threads_per_rank) + " -o '" + file.string() + "'",
                             scratch);
    INFO(o.out << o.err);
    REQUIRE(o.status == 0);
    CHECK(same_bytes(run_table(file), expected));
    CHECK(same_bytes(statistics(file, "top_tension_max"), statistics(reference, "top_tension_max")));
  }
}

TEST_CASE("a study killed at any moment resumes to the tables of an uninterrupted run",
          "[cli][study][slow]") {
  ScratchDirectory scratch;
  // 3600 s records: about 0.18 s per run here, 4 s for the 24 (600 s records took 0.9 s for all).
  const auto study = study_copy(scratch.path, "3600.0");
  const auto reference = scratch.path / "reference.h5";
  REQUIRE(
      run("run '" + study.string() + "' -q --threads 1 -o '" + reference.string() + "'", scratch).status ==
      0);

  const auto out = scratch.path / "killed.h5";
  const auto partial = io::ResultsFile::partial_path_for(out);
  const auto log = scratch.path / "log.txt";
  const std::vector<std::string> args{"run", study.string(), "--resume",  "--threads",
                                      "1",   "-o",           out.string()};
  // The first kill comes at start-up (maybe before the .partial exists); the next once the process has
  // written its .partial once (laid out: the start-up done), the last two once it has written it twice
  // (rows flushed too: run rows go to disk at least every StudyResults::flush_interval, 1 s), so the
  // kills land at start-up and in the middle on any machine, with about half the runs done before the
  // last. Fixed delays let an idle machine finish the study before its kills.
  const auto written = [&] {
    std::error_code error;
    const auto t = fs::last_write_time(partial, error);
    return error ? fs::file_time_type::min() : t;
  };
  int kills = 0;
  for (const int writes : {0, 1, 2, 2}) {
    if (fs::exists(out)) break;
    const pid_t pid = spawn(args, log);
    if (writes == 0) std::this_thread::sleep_for(std::chrono::milliseconds(30));
    auto last = written();
    for (int i = 0, seen = 0; i < 6000 && seen < writes && !fs::exists(out); ++i) {  // 60 s at most
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
      if (const auto t = written(); t != last) ++seen, last = t;
    }
    if (::kill(pid, SIGKILL) == 0) ++kills;
    wait_status(pid);
  }
  CHECK(kills == 4);
  CHECK(!fs::exists(out));
  const auto finish =
      run("run '" + study.string() + "' -q --resume --threads 2 -o '" + out.string() + "'", scratch);
  INFO(slurp(log) << finish.out << finish.err);
  REQUIRE(finish.status == 0);
  CHECK(same_bytes(run_table(out), run_table(reference)));
  CHECK(same_bytes(statistics(out, "top_tension_max"), statistics(reference, "top_tension_max")));
  CHECK(same_bytes(statistics(out, "payload_max_displacement"),
                   statistics(reference, "payload_max_displacement")));
  CHECK(!fs::exists(io::ResultsFile::partial_path_for(out)));
}

TEST_CASE("SIGTERM stops a study cleanly: what finished is on disk, and resume completes it",
          "[cli][study][slow]") {
  ScratchDirectory scratch;
  // 1200 s runs on one thread: about 0.2 s each here, some 5 s for the 24. The signal comes when the log
  // reports the first run done (a progress line follows each delivered run's row), not after a fixed
  // time: on a loaded machine none had finished at 0.9 s. Runs are left on any machine up to several
  // times faster than this one.
  const auto study = study_copy(scratch.path, "1200.0");
  const auto out = scratch.path / "stopped.h5";
  const auto log = scratch.path / "log.txt";
  const pid_t pid = spawn({"run", study.string(), "--threads", "1", "-o", out.string()}, log);
  for (int i = 0; i < 3000 && slurp(log).find("runs done") == std::string::npos; ++i)  // 60 s at most
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ::kill(pid, SIGTERM);
  const int status = wait_status(pid);
  const auto partial = io::ResultsFile::partial_path_for(out);
  REQUIRE(!fs::exists(out));  // it was stopped, not finished
  CHECK(status == 1);         // stopped, not failed: the log says how to continue
  CHECK_THAT(slurp(log), Catch::Contains("--resume"));
  REQUIRE(fs::exists(partial));
  const auto rows = run_table(partial);  // readable, with the runs that finished
  const auto done =
      std::count_if(rows.begin(), rows.end(), [](const study::RunRow& r) { return r.status != 0; });
  CHECK(done > 0);
  CHECK(done < 24);
  const auto o = run("run '" + study.string() + "' -q --resume -o '" + out.string() + "'", scratch);
  REQUIRE(o.status == 0);
  for (const auto& r : run_table(out))
    CHECK(r.status == static_cast<std::int32_t>(study::RunState::ok));
}

TEST_CASE("a dry run prints the plan and its cost and writes nothing", "[cli][study]") {
  ScratchDirectory scratch;
  const auto study = study_copy(scratch.path, "120.0");
  const auto o =
      run("run '" + study.string() + "' --dry-run -o '" + (scratch.path / "x.h5").string() + "'", scratch);
  CHECK(o.status == 0);
  CHECK_THAT(o.out, Catch::Contains("2 design variants x 2 sea states x 6 realisations = 24 runs"));
  CHECK_THAT(o.out, Catch::Contains("estimated cost"));
  CHECK(!fs::exists(scratch.path / "x.h5"));
  CHECK(!fs::exists(scratch.path / "x.h5.partial"));
}

TEST_CASE("a study whose factor breaks a design variant exits 2 and writes nothing", "[cli][study]") {
  ScratchDirectory scratch;
  auto study = study_copy(scratch.path, "120.0");
  std::string text = slurp(study);
  text.replace(text.find("values = [2000.0, 3000.0]"), 25, "values = [2000.0, -5.0]");
  std::ofstream(study) << text;
  const auto o = run("run '" + study.string() + "' -o '" + (scratch.path / "x.h5").string() + "'", scratch);
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("design variant 1"));
  CHECK_THAT(o.err, Catch::Contains("points[unit].mass = -5"));
  CHECK(!fs::exists(scratch.path / "x.h5.partial"));
  CHECK(!fs::exists(scratch.path / "x.h5"));
}

TEST_CASE("a screened study with no criteria to screen against exits 2 and writes nothing", "[cli][study]") {
  ScratchDirectory scratch;
  auto study = study_copy(scratch.path, "120.0");
  std::string text = slurp(study);
  text.replace(text.find("[simulation]\n"), 13, "[simulation]\nanalysis = \"screen\"\n");
  std::ofstream(study) << text;
  // The line of the inserted key: the one after [simulation].
  std::size_t line = 1;
  for (std::size_t i = 0; i < text.find("analysis = \"screen\""); ++i)
    line += text[i] == '\n' ? 1 : 0;
  const auto o = run("run '" + study.string() + "' -o '" + (scratch.path / "x.h5").string() + "'", scratch);
  CHECK(o.status == 2);
  CHECK_THAT(o.err, Catch::Contains("study.toml:" + std::to_string(line) + ": simulation.analysis"));
  CHECK_THAT(o.err, Catch::Contains("expected criteria to screen against"));
  CHECK(!fs::exists(scratch.path / "x.h5.partial"));
  CHECK(!fs::exists(scratch.path / "x.h5"));
}

TEST_CASE("info summarises a study's results file and exports its case table as CSV", "[cli][study]") {
  ScratchDirectory scratch;
  const auto study = study_copy(scratch.path, "30.0");
  const auto out = scratch.path / "r.h5";
  REQUIRE(run("run '" + study.string() + "' -q --threads 2 -o '" + out.string() + "'", scratch).status == 0);
  const auto info = run("info '" + out.string() + "'", scratch);
  CHECK(info.status == 0);
  CHECK_THAT(info.out, Catch::Contains("complete: 24 ok, 0 failed, 0 not run"));
  CHECK_THAT(info.out, Catch::Contains("points[unit].mass"));
  const auto csv = run("info --csv '" + out.string() + "'", scratch);
  CHECK(csv.status == 0);
  std::istringstream lines(csv.out);
  std::string header, line;
  std::getline(lines, header);
  CHECK_THAT(header, Catch::StartsWith("case_id,design,sea_state,points[unit].mass,hs,tp"));
  CHECK_THAT(header, Catch::Contains("top_tension_max.mpm"));
  int rows = 0;
  while (std::getline(lines, line))
    ++rows;
  CHECK(rows == 4);
}

TEST_CASE("slices of a study, merged, give the tables of one uninterrupted run", "[cli][study][slow]") {
  ScratchDirectory scratch;
  const auto study = study_copy(scratch.path, "30.0");
  const auto reference = scratch.path / "whole.h5";
  REQUIRE(
      run("run '" + study.string() + "' -q --threads 2 -o '" + reference.string() + "'", scratch).status ==
      0);
  // 24 runs in 5 slices: blocks of 4 or 5 runs, which cut cases (of 6 runs) apart.
  std::string files;
  for (int k = 1; k <= 5; ++k) {
    const auto file = scratch.path / ("slice" + std::to_string(k) + ".h5");
    const auto o = run("run '" + study.string() + "' -q --threads 2 --slice " + std::to_string(k) +
                           "/5 -o '" + file.string() + "'",
                       scratch);
    INFO(o.out << o.err);
    REQUIRE(o.status == 0);
    CHECK_THAT(o.out, Catch::Contains("slice " + std::to_string(k) + "/5 complete"));
    const auto rows = run_table(file);
    const auto done =
        std::count_if(rows.begin(), rows.end(), [](const study::RunRow& r) { return r.status != 0; });
    CHECK(done == 24 * k / 5 - 24 * (k - 1) / 5);  // study::Slice's block: [N (K-1) / 5, N K / 5)
    files = " '" + file.string() + "'" + files;    // in reverse order: merge takes them in any order
  }
  const auto info = run("info '" + (scratch.path / "slice2.h5").string() + "'", scratch);
  CHECK_THAT(info.out, Catch::Contains("slice 2/5, runs 4 to 8, complete: 5 ok"));

  const auto merged = scratch.path / "merged.h5";
  const auto o = run("merge '" + study.string() + "'" + files + " -q -o '" + merged.string() + "'", scratch);
  INFO(o.out << o.err);
  REQUIRE(o.status == 0);
  CHECK(same_bytes(run_table(merged), run_table(reference)));
  for (const auto* metric : {"top_tension_max", "payload_max_displacement"})
    CHECK(same_bytes(statistics(merged, metric), statistics(reference, metric)));
  const auto f = io::hdf5::File::open(merged, io::hdf5::File::Access::read_only);
  CHECK(f.open_group("study").int_attribute("complete") == 1);
  CHECK(f.open_group("study").open_group("time_series").contains("run_3"));  // kept series, run again

  SECTION("a missing slice, a slice twice or a bad --slice is an input error that writes nothing") {
    const auto out = scratch.path / "bad.h5";
    const auto s = "'" + study.string() + "' ";
    const auto missing = run(
        "merge " + s + "'" + (scratch.path / "slice1.h5").string() + "' -o '" + out.string() + "'", scratch);
    CHECK(missing.status == 2);
    CHECK_THAT(missing.err, Catch::Contains("slice(s) 2, 3, 4, 5 of 5 missing"));
    const auto twice = run(
        "merge " + s + files + " '" + (scratch.path / "slice1.h5").string() + "' -o '" + out.string() + "'",
        scratch);
    CHECK(twice.status == 2);
    CHECK_THAT(twice.err, Catch::Contains("are both slice 1/5"));
    for (const auto* bad : {"0/5", "6/5", "2", "a/b", "1/0"}) {
      const auto o2 = run("run " + s + "--slice " + bad + " -o '" + out.string() + "'", scratch);
      CHECK(o2.status == 2);
      CHECK_THAT(o2.err, Catch::Contains("is not K/N"));
    }
    CHECK(!fs::exists(out));
    CHECK(!fs::exists(io::ResultsFile::partial_path_for(out)));
  }
}
