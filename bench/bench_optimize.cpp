// SPDX-License-Identifier: MIT
// Optimisations of the shipped studies on one rank: evaluations to converge per start (its NLopt stop, not
// the study's evaluation cap: the shipped compensator and AHC studies stop at 6 to stay small in the test
// suite), rounds, wall time and the workers' idle share (1 - time in runs / (wall time x threads)): with S
// starts each batch holds S evaluations x sea states x realisations runs, and the idle share is what the
// rounds' tails and NLopt's steps between them cost. The target is <= 10 % with 2 starts on 2 cores.
//   build/bench/bench_optimize [--threads N] [--starts S] [--max-evaluations E] [--study FILE]
//   (default: every studies/optimize_*.toml in turn, 2 threads, the study's starts, at most 200
//   evaluations per start; --max-evaluations 0 keeps the study's own cap)
// Prints a table per study. Asserts nothing.
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "seacable/io/load_study.hpp"
#include "seacable/io/optimize_runs.hpp"

using namespace seacable;

namespace {

void bench(const study::MpiSession& mpi, const std::string& file, int threads, std::int64_t starts,
           std::int64_t max_evaluations) {
  const auto input = io::load_study(file);
  const study::Plan plan(input.study);
  auto settings = io::optimize_settings(input, plan);
  if (starts > 0) settings.problem.starts = starts;
  if (max_evaluations > 0) settings.problem.stopping.max_evaluations = max_evaluations;
  const auto simulate = io::optimize_run_function(input, plan);
  std::atomic<std::int64_t> busy_ns{0};
  const optimize::PointRun run = [&](const optimize::Point& p, const study::RunSpec& spec,
                                     const std::atomic<bool>& cancel) {
    const auto t0 = std::chrono::steady_clock::now();
    auto row = simulate(p, spec, cancel);
    busy_ns +=
        std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t0).count();
    return row;
  };
  study::ExecutorOptions options;
  options.threads = threads;
  const auto t0 = std::chrono::steady_clock::now();
  const auto r = optimize::run(mpi, settings, run, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double busy = static_cast<double>(busy_ns.load()) * 1e-9;
  std::printf("\n%s: %s, %lld design(s) x %lld start(s), at most %lld evaluations each, %d thread(s)\n",
              file.c_str(), settings.problem.algorithm.c_str(), static_cast<long long>(settings.designs),
              static_cast<long long>(settings.problem.starts),
              static_cast<long long>(settings.problem.stopping.max_evaluations), threads);
  std::printf("| design | start | evaluations | to its best | outcome |\n|---|---|---|---|---|\n");
  for (const auto& st : r.starts) {
    std::int64_t to_best = 0;  // the best's rank among the start's own evaluations
    for (const auto& e : r.history)
      if (e.start == static_cast<std::int64_t>(&st - r.starts.data()) && e.index <= st.best) ++to_best;
    std::printf("| %lld | %lld | %lld | %lld | %s |\n", static_cast<long long>(st.design),
                static_cast<long long>(st.start), static_cast<long long>(st.evaluations),
                static_cast<long long>(to_best), st.outcome.c_str());
  }
  std::printf(
      "\n| evaluations | rounds | runs | wall s | workers busy s | idle share "
      "|\n|---|---|---|---|---|---|\n");
  std::printf("| %zu | %lld | %lld | %.2f | %.2f | %.1f %% |\n", r.history.size() + r.validation.size(),
              static_cast<long long>(r.rounds), static_cast<long long>(r.runs), wall, busy,
              100.0 * (1.0 - busy / (wall * threads)));
}

}  // namespace

int main(int argc, char** argv) {
  const study::MpiSession mpi;  // one rank: the busy time is summed in this process
  int threads = 2;
  std::int64_t starts = 0, max_evaluations = 200;
  std::vector<std::string> files;
  for (int i = 1; i + 1 < argc; ++i) {
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--starts") == 0) starts = std::atoll(argv[i + 1]);
    if (std::strcmp(argv[i], "--max-evaluations") == 0) max_evaluations = std::atoll(argv[i + 1]);
    if (std::strcmp(argv[i], "--study") == 0) files.emplace_back(argv[i + 1]);
  }
  if (files.empty())
    for (const char* name : {"optimize_buoys", "optimize_compensator", "optimize_ahc"})
      files.push_back(std::string(SEACABLE_BENCH_SOURCE_DIR) + "/studies/" + name + ".toml");
  for (const auto& file : files)
    bench(mpi, file, threads, starts, max_evaluations);
  return 0;
}
