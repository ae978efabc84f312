// SPDX-License-Identifier: MIT
// The cost of a single run's output (issue 19): `seacable simulate` on the benchmark wire (600 s, implicit,
// automatic step) records its time series and writes them with the run to a results file. For two output
// intervals, measures the run alone without series ("bare"), and the run with its whole output (results
// file created, series recorded and written, file committed: close, fsync, rename) two ways: streamed to the
// file as recorded (io::SeriesWriter, what `simulate` does) and held in memory and written after the run
// (TimeSeries + write_run, what `simulate` did before). Each measurement runs in a fresh process, as
// `simulate` does (a process that ran before has its heap already faulted in, which hides the cost of the
// memory), best of seven, taking turns; CPU time (user + system) is what the output costs, robust to other
// work on a shared machine; wall time adds waiting for the disk (fsync). Share = (with output - bare) / with
// output. Prints a table. Usage: bench_simulate_output [duration_s] (600)
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <filesystem>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/run_output.hpp"
#include "seacable/io/series_writer.hpp"

using namespace seacable;

namespace {

enum class Output { none, streamed, in_memory };

struct Cost {
  double cpu = 1e9, wall = 1e9;  ///< s
};

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The run, and unless `output` is none its results file; in this process.
Cost run_once(const model::Model& m, Output output, const std::filesystem::path& path) {
  const waves::StillWater water;
  const double cpu = cpu_seconds();
  const auto wall = std::chrono::steady_clock::now();
  if (output == Output::none) {
    (void)cable::simulate(m, water, {.record_series = false});
  } else {
    io::ResultsFile file(path, {"bench", "", "bench_simulate_output", "", "", 1, 1});
    auto group = file.root().create_group("run");
    io::SeriesWriter series(group, m.simulation.output_interval);
    const bool streamed = output == Output::streamed;
    const auto run =
        cable::simulate(m, water, {.record_series = !streamed, .series_sink = streamed ? &series : nullptr});
    series.finish();
    io::write_run(group, m, run);
    file.commit();
  }
  return {cpu_seconds() - cpu,
          std::chrono::duration<double>(std::chrono::steady_clock::now() - wall).count()};
}

/// One run in a fresh child process.
Cost run_in_child(const model::Model& m, Output output, const std::filesystem::path& path) {
  int pipe_ends[2];
  if (pipe(pipe_ends) != 0) std::exit(1);
  const pid_t child = fork();
  if (child == 0) {
    const Cost c = run_once(m, output, path);
    if (write(pipe_ends[1], &c, sizeof c) != static_cast<ssize_t>(sizeof c)) _exit(1);
    _exit(0);
  }
  Cost c;
  const bool got = read(pipe_ends[0], &c, sizeof c) == static_cast<ssize_t>(sizeof c);
  close(pipe_ends[0]);
  close(pipe_ends[1]);
  int status = 0;
  waitpid(child, &status, 0);
  if (!got) std::exit(1);
  return c;
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 600.0;
  const auto path = std::filesystem::temp_directory_path() / "seacable-bench-simulate-output.h5";
  std::printf("%-10s %-10s %9s %10s %10s %10s %10s\n", "output [s]", "series", "size [MB]", "cpu [s]",
              "share [%]", "wall [s]", "share [%]");
  for (const double interval : {0.05, 1.0}) {
    model::Model m = bench::benchmark_case(50, model::Integrator::implicit, std::nullopt, duration);
    m.simulation.output_interval = interval;
    // The three kinds take turns, seven rounds, so that a change in the machine's load hits them alike.
    const std::array<Output, 3> kinds{Output::none, Output::streamed, Output::in_memory};
    std::array<Cost, 3> best{};
    std::array<double, 3> size{};
    for (int round = 0; round < 7; ++round)
      for (std::size_t k = 0; k < kinds.size(); ++k) {
        const Cost c = run_in_child(m, kinds[k], path);
        best[k].cpu = std::min(best[k].cpu, c.cpu);
        best[k].wall = std::min(best[k].wall, c.wall);
        if (kinds[k] != Output::none) size[k] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
      }
    const Cost& bare = best[0];
    std::printf("%-10.2f %-10s %9s %10.3f %10s %10.3f %10s\n", interval, "none", "-", bare.cpu, "-",
                bare.wall, "-");
    for (std::size_t k = 1; k < kinds.size(); ++k)
      std::printf("%-10.2f %-10s %9.2f %10.3f %10.1f %10.3f %10.1f\n", interval,
                  k == 1 ? "streamed" : "in memory", size[k], best[k].cpu,
                  100.0 * (best[k].cpu - bare.cpu) / best[k].cpu, best[k].wall,
                  100.0 * (best[k].wall - bare.wall) / best[k].wall);
    std::filesystem::remove(path);
  }
  return 0;
}
