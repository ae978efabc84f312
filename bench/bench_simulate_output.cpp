// SPDX-License-Identifier: MIT
// The cost of a single run's output (issue 19): `seacable simulate` on the benchmark wire (600 s, implicit,
// automatic step) records its time series and writes them with the run to a results file. For two output
// intervals, times (best of three each, wall clock) the run alone without series ("bare"), and the run with
// its whole output (results file created, series recorded, written, file committed: close, fsync, rename)
// two ways: streamed to the file as recorded (io::SeriesWriter, what `simulate` does) and held in memory and
// written after the run (TimeSeries + write_run). The output's share is (with output - bare) / with output.
// Prints a table. Usage: bench_simulate_output [duration_s] (600)
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "benchmark_case.hpp"
#include "seacable/cable/simulation.hpp"
#include "seacable/io/results_file.hpp"
#include "seacable/io/run_output.hpp"
#include "seacable/io/series_writer.hpp"

using namespace seacable;

namespace {

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// The run and its results file, the series streamed (as `simulate`) or held in memory; wall seconds.
double run_with_output(const model::Model& m, const waves::WaterKinematics& water,
                       const std::filesystem::path& path, bool streamed) {
  const auto start = std::chrono::steady_clock::now();
  io::ResultsFile file(path, {"bench", "", "bench_simulate_output", "", "", 1, 1});
  auto group = file.root().create_group("run");
  io::SeriesWriter series(group, m.simulation.output_interval);
  const auto run =
      cable::simulate(m, water, {.record_series = !streamed, .series_sink = streamed ? &series : nullptr});
  series.finish();
  io::write_run(group, m, run);
  file.commit();
  return seconds_since(start);
}

}  // namespace

int main(int argc, char** argv) {
  const double duration = argc > 1 ? std::atof(argv[1]) : 600.0;
  const auto path = std::filesystem::temp_directory_path() / "seacable-bench-simulate-output.h5";
  const waves::StillWater water;
  std::printf("%10s %10s %10s %12s %10s %13s %10s\n", "output [s]", "size [MB]", "bare [s]", "streamed [s]",
              "share [%]", "in memory [s]", "share [%]");
  for (const double interval : {0.05, 1.0}) {
    model::Model m = bench::benchmark_case(50, model::Integrator::implicit, std::nullopt, duration);
    m.simulation.output_interval = interval;
    double bare = 1e9, streamed = 1e9, in_memory = 1e9, size = 0;
    for (int repeat = 0; repeat < 3; ++repeat) {
      bare = std::min(bare, cable::simulate(m, water, {.record_series = false}).wall_time);
      streamed = std::min(streamed, run_with_output(m, water, path, true));
      size = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
      in_memory = std::min(in_memory, run_with_output(m, water, path, false));
    }
    std::printf("%10.2f %10.2f %10.3f %12.3f %10.1f %13.3f %10.1f\n", interval, size, bare, streamed,
                100.0 * (streamed - bare) / streamed, in_memory, 100.0 * (in_memory - bare) / in_memory);
    std::filesystem::remove(path);
  }
  return 0;
}
