// SPDX-License-Identifier: MIT
// The envelope search against the brute-force Hs grid on one rank: runs spent, rounds, wall time and the
// workers' busy share (the time they spend in runs over wall time x threads: rounds must not starve them
// while a few cells finish).
//   build/bench/bench_envelope [--threads N] [--study FILE]     (default studies/envelope_lift.toml)
// Prints a table. Asserts nothing.
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/load_study.hpp"

using namespace seacable;

int main(int argc, char** argv) {
  const study::MpiSession mpi;  // one rank: the busy share is summed in this process
  int threads = omp_get_max_threads();
  std::string file = std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/envelope_lift.toml";
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--study") == 0) file = argv[i + 1];
  }
  const auto input = io::load_study(file);
  const study::Plan plan(input.study);
  const auto simulate = io::envelope_run_function(input, plan);
  std::atomic<std::int64_t> busy_ns{0};
  const envelope::SeaStateRun run = [&](const envelope::SeaStateQuery& q, const study::RunSpec& spec,
                                        const std::atomic<bool>& cancel) {
    const auto t0 = std::chrono::steady_clock::now();
    auto row = simulate(q, spec, cancel);
    busy_ns +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
    return row;
  };
  study::ExecutorOptions options;
  options.threads = threads;
  std::printf("%s, %d thread(s)\n", file.c_str(), threads);
  std::printf(
      "| mode | sea states | runs | rounds | wall s | runs/s | workers busy "
      "|\n|---|---|---|---|---|---|---|\n");
  std::vector<envelope::CellLimit> reference;
  for (const bool grid : {false, true}) {
    auto settings = io::envelope_settings(input, plan);
    settings.full_grid = grid;
    busy_ns = 0;
    const auto t0 = std::chrono::steady_clock::now();
    const auto result = envelope::search(mpi, settings, run, options);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("| %s | %zu | %lld | %lld | %.2f | %.1f | %.1f %% |\n", grid ? "full grid" : "search",
                result.sea_states.size(), static_cast<long long>(result.runs),
                static_cast<long long>(result.rounds), wall, static_cast<double>(result.runs) / wall,
                100.0 * static_cast<double>(busy_ns.load()) * 1e-9 / (wall * threads));
    if (!grid) {
      reference = result.cells;
      continue;
    }
    bool same = reference.size() == result.cells.size();
    for (std::size_t i = 0; same && i < reference.size(); ++i)
      same = (reference[i].last_pass == result.cells[i].last_pass ||
              (std::isnan(reference[i].last_pass) && std::isnan(result.cells[i].last_pass))) &&
             reference[i].governing == result.cells[i].governing;
    std::printf("limits of the search and the grid: %s\n", same ? "the same in every cell" : "DIFFERENT");
  }
  return 0;
}
