// SPDX-License-Identifier: MIT
// ResultsFile: the .partial-then-rename rule, provenance attributes, crash survival, and the h5py recipe.
#include <hdf5.h>
#include <sys/wait.h>
#include <unistd.h>

#include <catch2/catch.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include "hdf5_test_support.hpp"
#include "seacable/build_info.hpp"
#include "seacable/io/results_file.hpp"

namespace io = seacable::io;
namespace h5 = seacable::io::hdf5;
using seacable_test::Id;

namespace {

struct TensionRow {
  std::int64_t run_id;
  double max_tension;
  const char* status;
};

h5::CompoundType<TensionRow> run_type() {
  return h5::CompoundType<TensionRow>{}
      .add("run_id", &TensionRow::run_id)
      .add("max_tension", &TensionRow::max_tension, "N")
      .add("status", &TensionRow::status);
}

io::Provenance sample_provenance() {
  io::Provenance provenance;
  provenance.input_path = "studies/lift.toml";
  provenance.input_text = "[study]\nname = \"lift\"\n";
  provenance.command_line = "seacable run studies/lift.toml";
  provenance.host = "node042";
  provenance.start_time_utc = "2026-12-12T18:04:05Z";
  provenance.mpi_ranks = 8;
  provenance.threads = 16;
  return provenance;
}

const std::regex iso8601_utc(R"(\d{4}-\d{2}-\d{2}T\d{2}:\d{2}:\d{2}Z)");

std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

}  // namespace

TEST_CASE("a results file is NAME.partial until commit, then NAME", "[io][results]") {
  const seacable_test::TempDir dir;
  const auto final_path = dir / "results.h5";
  io::ResultsFile results(final_path, sample_provenance());
  CHECK(results.partial_path() == dir / "results.h5.partial");
  CHECK(io::ResultsFile::partial_path_for("out/a.h5") == std::filesystem::path("out/a.h5.partial"));
  CHECK(std::filesystem::exists(results.partial_path()));
  CHECK_FALSE(std::filesystem::exists(final_path));

  auto runs = results.root().create_table("runs", run_type());
  const std::vector<TensionRow> batch{{0, 1.0e5, "ok"}, {1, 2.0e5, "ok"}};
  runs.append(batch);
  results.flush();
  CHECK_FALSE(std::filesystem::exists(final_path));

  results.commit();
  CHECK(results.committed());
  CHECK(std::filesystem::exists(final_path));
  CHECK_FALSE(std::filesystem::exists(results.partial_path()));
  CHECK_THROWS_AS(results.root(), io::ResultsError);
  CHECK_THROWS_AS(results.commit(), io::ResultsError);

  const Id file = seacable_test::open_file(final_path);
  CHECK(seacable_test::dims_of(seacable_test::open_dataset(file, "/runs")) == std::vector<hsize_t>{2});
  CHECK(seacable_test::has_attribute(file, "end_time_utc"));
}

TEST_CASE("a results file destroyed without commit stays .partial and readable", "[io][results]") {
  const seacable_test::TempDir dir;
  const auto final_path = dir / "results.h5";
  const auto partial_path = io::ResultsFile::partial_path_for(final_path);
  std::ofstream(final_path) << "results of an earlier study";
  try {
    io::ResultsFile results(final_path, sample_provenance());
    auto runs = results.root().create_table("runs", run_type());
    runs.append(TensionRow{0, 1.0e5, "ok"});
    results.flush();
    throw std::runtime_error("run 1 diverged and the study was aborted");
  } catch (const std::runtime_error&) {
  }
  REQUIRE(std::filesystem::exists(partial_path));
  CHECK(read_text(final_path) == "results of an earlier study");  // never touched without commit
  const Id file = seacable_test::open_file(partial_path);
  CHECK(seacable_test::read_string_attribute(file, "format") == "seacable-results");
  CHECK_FALSE(seacable_test::has_attribute(file, "end_time_utc"));
  CHECK(seacable_test::dims_of(seacable_test::open_dataset(file, "/runs")) == std::vector<hsize_t>{1});
}

TEST_CASE("commit replaces an earlier file of the final name", "[io][results]") {
  const seacable_test::TempDir dir;
  const auto final_path = dir / "results.h5";
  std::ofstream(final_path) << "stale";
  io::ResultsFile results(final_path, sample_provenance());
  CHECK(read_text(final_path) == "stale");
  results.commit();
  CHECK(H5Fis_hdf5(final_path.c_str()) > 0);
}

TEST_CASE("rows flushed before a crash survive in the .partial", "[io][results]") {
  const seacable_test::TempDir dir;
  const auto final_path = dir / "results.h5";
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    // The child writes, flushes, writes more, and dies without closing anything, as a killed job would.
    int status = 1;
    try {
      io::ResultsFile results(final_path, sample_provenance());
      auto runs = results.root().create_table("runs", run_type(), h5::StreamOptions{4, 0});
      for (std::int64_t i = 0; i < 10; ++i)
        runs.append(TensionRow{i, 1000.0 * static_cast<double>(i), "ok"});
      results.flush();
      for (std::int64_t i = 10; i < 15; ++i)
        runs.append(TensionRow{i, 0.0, "unflushed"});
      status = 0;
    } catch (...) {
    }
    std::_Exit(status);
  }
  int status = 0;
  REQUIRE(::waitpid(child, &status, 0) == child);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  CHECK_FALSE(std::filesystem::exists(final_path));
  const auto partial_path = io::ResultsFile::partial_path_for(final_path);
  REQUIRE(std::filesystem::exists(partial_path));
  const Id file = seacable_test::open_file(partial_path);
  CHECK(seacable_test::read_string_attribute(file, "host") == "node042");
  const Id dataset = seacable_test::open_dataset(file, "/runs");
  const auto rows = seacable_test::dims_of(dataset).at(0);
  REQUIRE(rows >= 10);
  const Id memory(H5Tcreate(H5T_COMPOUND, sizeof(double)), H5Tclose);
  H5Tinsert(memory, "max_tension", 0, H5T_NATIVE_DOUBLE);
  std::vector<double> tension(rows);
  REQUIRE(H5Dread(dataset, memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, tension.data()) >= 0);
  for (std::size_t i = 0; i < 10; ++i)
    CHECK(tension[i] == 1000.0 * static_cast<double>(i));
}

TEST_CASE("the root carries the provenance attributes", "[io][results]") {
  const seacable_test::TempDir dir;
  const auto final_path = dir / "results.h5";
  auto provenance = sample_provenance();
  provenance.input_text =
      std::string(200'000, 'x') + "\n# a study file larger than HDF5's 64 KiB header limit";
  {
    io::ResultsFile results(final_path, provenance);
    results.commit();
  }
  const Id file = seacable_test::open_file(final_path);
  using seacable_test::read_int64_attribute;
  using seacable_test::read_string_attribute;
  CHECK(read_string_attribute(file, "format") == "seacable-results");
  CHECK(read_int64_attribute(file, "format_version") == 1);
  CHECK(read_string_attribute(file, "seacable_version") == seacable::version());
  CHECK(read_string_attribute(file, "git_describe") == seacable::git_describe());
  CHECK(read_string_attribute(file, "input_file") == provenance.input_path);
  CHECK(read_string_attribute(file, "input_text") == provenance.input_text);
  CHECK(read_string_attribute(file, "command_line") == provenance.command_line);
  CHECK(read_string_attribute(file, "host") == "node042");
  CHECK(read_string_attribute(file, "start_time_utc") == "2026-12-12T18:04:05Z");
  CHECK(std::regex_match(read_string_attribute(file, "end_time_utc"), iso8601_utc));
  CHECK(read_int64_attribute(file, "mpi_ranks") == 8);
  CHECK(read_int64_attribute(file, "threads") == 16);
}

TEST_CASE("empty host and start time are filled in when the file is created", "[io][results]") {
  const seacable_test::TempDir dir;
  auto provenance = sample_provenance();
  provenance.host.clear();
  provenance.start_time_utc.clear();
  const io::ResultsFile results(dir / "results.h5", provenance);
  const Id file = seacable_test::open_file(results.partial_path());
  CHECK(seacable_test::read_string_attribute(file, "host") == io::host_name());
  const auto start = seacable_test::read_string_attribute(file, "start_time_utc");
  CHECK(std::regex_match(start, iso8601_utc));
}

TEST_CASE("a results file in a missing directory fails with its path", "[io][results]") {
  const seacable_test::TempDir dir;
  const auto final_path = dir / "missing" / "results.h5";
  CHECK_THROWS_WITH(io::ResultsFile(final_path, sample_provenance()),
                    Catch::Matchers::Contains(final_path.string() + ".partial"));
  CHECK_THROWS_AS(io::ResultsFile(dir.path() / "", sample_provenance()), io::ResultsError);
  auto no_threads = sample_provenance();
  no_threads.threads = 0;
  CHECK_THROWS_WITH(io::ResultsFile(dir / "results.h5", no_threads),
                    Catch::Matchers::Contains("threads (0)"));
  CHECK_FALSE(std::filesystem::exists(dir / "results.h5.partial"));  // nothing written for bad provenance
}

TEST_CASE("provenance helpers: UTC time, host name, shell-quoted command line", "[io][results]") {
  CHECK(std::regex_match(io::utc_now_iso8601(), iso8601_utc));
  CHECK_FALSE(io::host_name().empty());

  std::vector<std::string> arguments{"seacable",    "run", "my study.toml", "--set",
                                     "name='lift'", "",    "a\"b$c",        "--threads=8"};
  std::vector<char*> argv;
  for (auto& argument : arguments)
    argv.push_back(argument.data());
  const auto line = io::join_command_line(static_cast<int>(argv.size()), argv.data());
  CHECK(line == R"(seacable run 'my study.toml' --set 'name='\''lift'\''' '' 'a"b$c' --threads=8)");

  // The proof that matters: a POSIX shell splits the line back into the same arguments.
  FILE* shell = ::popen(("printf '%s\\n' " + line).c_str(), "r");
  REQUIRE(shell != nullptr);
  std::string output;
  for (int c = std::fgetc(shell); c != EOF; c = std::fgetc(shell))
    output += static_cast<char>(c);
  REQUIRE(::pclose(shell) == 0);
  std::string expected;
  for (const auto& argument : arguments)
    expected += argument + "\n";
  CHECK(output == expected);
}

TEST_CASE("the h5py recipe in docs/results-format.md reads a results file", "[io][results][python]") {
  if (std::system("/usr/bin/python3 -c 'import h5py' >/dev/null 2>&1") != 0) {
    WARN("skipped: /usr/bin/python3 with h5py is not available");
    return;
  }
  const seacable_test::TempDir dir;
  const auto final_path = dir / "results.h5";
  {
    io::ResultsFile results(final_path, sample_provenance());
    auto runs = results.root().create_table("runs", run_type(), h5::StreamOptions{8, 4});
    runs.append(std::vector<TensionRow>{{0, 1.5e5, "ok"}, {1, 2.5e5, "diverged"}});
    auto tension = results.root().create_matrix_stream("tension", 2);
    tension.set_attribute("units", "N");
    tension.append(std::vector<double>{1.0, 2.0, 3.0, 4.0});
    results.commit();
  }
  const std::string command = std::string("/usr/bin/python3 ") + SEACABLE_SOURCE_DIR +
                              "/tests/io/read_results.py " + SEACABLE_SOURCE_DIR +
                              "/docs/results-format.md " + final_path.string();
  CHECK(std::system(command.c_str()) == 0);
}
