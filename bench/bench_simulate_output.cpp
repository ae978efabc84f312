// SPDX-License-Identifier: MIT
// The cost of a single run's output (issue 19): `seacable simulate` on the benchmark wire (600 s, implicit,
// automatic step) records its time series in the run and then writes them with the run to a results file.
// For two output intervals, times the run without series, the run recording them, and the write (HDF5
// datasets, then the commit: close, fsync, rename), each the best of three; prints a table. The output's
// share is (recording's extra run time + write) / (run + write). Usage: bench_simulate_output [duration_s]
// (600)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/run_output.hpp"

using namespace seacable;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 600.0;
  const auto path = std::filesystem::temp_directory_path() / "seacable-bench-simulate-output.h5";
  const waves::StillWater water;
  std::printf("%10s %8s %10s %12s %12s %10s %10s %10s %12s\n", "output [s]", "samples", "size [MB]",
              "run bare [s]", "run rec [s]", "write [s]", "commit [s]", "total [s]", "output [%]");
  for (const double interval : {0.05, 1.0}) {
    model::Model m = bench::benchmark_case(50, model::Integrator::implicit, std::nullopt, duration);
    m.simulation.output_interval = interval;
    // The best of three of each, so that other work on a shared machine does not count as output.
    double bare = 1e9, run = 1e9, write = 1e9, commit = 1e9;
    cable::RunResult recorded;
    for (int repeat = 0; repeat < 3; ++repeat) {
      bare = std::min(bare, cable::simulate(m, water, {.record_series = false}).wall_time);
      recorded = cable::simulate(m, water, {.record_series = true});
      run = std::min(run, recorded.wall_time);
      const auto start = std::chrono::steady_clock::now();
      io::ResultsFile file(path, {"bench", "", "bench_simulate_output", "", "", 1, 1});
      auto group = file.root().create_group("run");
      io::write_run(group, m, recorded);
      const auto before_commit = std::chrono::steady_clock::now();
      file.commit();
      commit = std::min(commit, seconds_since(before_commit));
      write = std::min(write, seconds_since(start));
    }
    const double total = run + write;
    // The output's share: the recording's extra time in the run plus the write, over the whole command.
    const double output = std::max(0.0, run - bare) + write;
    std::printf("%10.2f %8zu %10.2f %12.3f %12.3f %10.3f %10.3f %10.3f %12.1f\n", interval,
                recorded.series.time.size(), static_cast<double>(std::filesystem::file_size(path)) / 1e6,
                bare, run, write, commit, total, 100.0 * output / total);
    std::filesystem::remove(path);
  }
  return 0;
}
