// SPDX-License-Identifier: MIT
// The study driver's throughput, overhead and memory on whatever ranks and threads it is started with:
//   build/bench/bench_study [--threads N] [--tiny RUNS] [--study FILE] [--realisations R]
// Prints one table row per measurement; bench/bench_study.sh runs the configurations of issue 5 (1 and 2
// threads, 1 and 2 ranks, 8 oversubscribed ranks with tiny runs) and prints them together. Asserts nothing.
#include <sys/resource.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>

#include "seacable/io/load_study.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/io/study_runs.hpp"
#include "seacable/study/executor.hpp"
#include "seacable/study/parallel.hpp"

using namespace seacable;

namespace {

double peak_rss_mib() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return static_cast<double>(usage.ru_maxrss) / 1024.0;  // Linux reports KiB
}

void row(const study::MpiSession& mpi, const char* what, std::int64_t runs, int threads,
         const study::ExecutionSummary& s) {
  if (mpi.rank() != 0) return;
  std::printf("%-34s %8lld %5d %7d %10.3g %12.4g %10.2f %9.1f\n", what, static_cast<long long>(runs),
              mpi.size(), threads, s.seconds, static_cast<double>(s.completed) / s.seconds,
              100.0 * s.driver_seconds / s.seconds, peak_rss_mib());
}

}  // namespace

int main(int argc, char** argv) {
  study::MpiSession mpi(argc, argv);
  int threads = 1;
  std::int64_t tiny = 0, realisations = 0;
  std::string file;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--threads") == 0) threads = std::atoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--tiny") == 0) tiny = std::atoll(argv[i + 1]);
    if (std::strcmp(argv[i], "--study") == 0) file = argv[i + 1];
    if (std::strcmp(argv[i], "--realisations") == 0) realisations = std::atoll(argv[i + 1]);
  }
  if (mpi.rank() == 0 && std::getenv("SEACABLE_BENCH_NO_HEADER") == nullptr)
    std::printf("%-34s %8s %5s %7s %10s %12s %10s %9s\n", "case", "runs", "ranks", "threads", "wall s",
                "runs per s", "driver %", "peak MiB");
  study::ExecutorOptions options;
  options.threads = threads;

  if (tiny > 0) {
    // Runs that cost nothing: what is measured is the scheduler (chunks, messages, the sink) alone.
    study::Study s;
    s.realisations = tiny;
    const study::Plan plan(s);
    const auto runs = plan.runs(0, plan.runs());
    const study::RunFunction run = [](const study::RunSpec& r, const std::atomic<bool>&) {
      study::RunRow out;
      out.status = 1;
      out.run_id = r.run_id;
      return out;
    };
    std::int64_t sum = 0;
    const auto summary = study::execute(
        mpi, runs, run, [&](std::size_t, const study::RunRow& r) { sum += r.run_id; }, options);
    row(mpi, "scheduler, empty runs", plan.runs(), threads, summary);
    return 0;
  }

  // A real study: every run simulated, every row streamed into a results file as `seacable run` does.
  auto input = io::load_study(file);
  if (realisations > 0) input.study.realisations = realisations;
  const study::Plan plan(input.study);
  const auto run = io::study_run_function(input, plan);
  const auto out =
      std::filesystem::temp_directory_path() / ("seacable-bench-study-" + std::to_string(getpid()) + ".h5");
  std::optional<io::StudyResults> results;
  if (mpi.rank() == 0)
    results.emplace(io::StudyResults::create(
        out, {file, input.text, "bench_study", "", "", mpi.size(), threads}, input, plan));
  const auto runs = plan.runs(0, plan.runs());
  const auto summary = study::execute(
      mpi, runs, run, [&](std::size_t, const study::RunRow& r) { results->write(r); }, options);
  if (mpi.rank() == 0) {
    results->flush();
    results.reset();
    std::filesystem::remove(io::ResultsFile::partial_path_for(out));
  }
  row(mpi, std::filesystem::path(file).filename().c_str(), plan.runs(), threads, summary);
  return 0;
}
