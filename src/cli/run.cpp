// SPDX-License-Identifier: MIT
// `seacable run STUDY -o results.h5`: every run of a study on all ranks and threads, streamed to the
// results file, resumable after a kill, with the case statistics at the end.
#include <omp.h>
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/results_error.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/io/study_runs.hpp"
#include "seacable/study/executor.hpp"
#include "seacable/study/parallel.hpp"
#include "seacable/study/run_case.hpp"
#include "seacable/study/slice.hpp"
#include "stop_signal.hpp"
#include "study_start.hpp"
#include "study_summary.hpp"

namespace seacable::cli {
namespace {

struct RunOptions {
  std::string file;
  std::string output;
  bool resume = false;
  bool dry_run = false;
  bool quiet = false;
  int threads = 0;
  std::optional<study::Slice> slice;  ///< --slice K/N: only the K-th of N blocks of runs (a job array's task)
};

/// A progress bar on a terminal, a log line every few seconds otherwise.
class Progress {
 public:
  Progress(std::int64_t already_done, std::int64_t total, bool quiet)
      : base_(already_done),
        total_(total),
        quiet_(quiet),
        terminal_(::isatty(STDERR_FILENO) != 0),
        start_(std::chrono::steady_clock::now()) {}

  void update(std::int64_t done_now, bool last) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (!terminal_ && !last && std::chrono::duration<double>(now - last_log_).count() < 5.0) return;
    last_log_ = now;
    const std::int64_t done = base_ + done_now;
    const double rate = elapsed > 0 ? static_cast<double>(done_now) / elapsed : 0.0;
    const double eta = rate > 0 ? static_cast<double>(total_ - done) / rate : 0.0;
    char text[160];
    if (terminal_) {
      const int width = 30;
      const int filled = total_ > 0 ? static_cast<int>(width * done / total_) : width;
      std::string bar(static_cast<std::size_t>(filled), '#');
      bar.resize(width, '.');
      std::snprintf(text, sizeof text, "\r  [%s] %lld/%lld runs, %.3g runs/s, ETA %.0f s   ", bar.c_str(),
                    static_cast<long long>(done), static_cast<long long>(total_), rate, eta);
      std::cerr << text << (last ? "\n" : "") << std::flush;
    } else {
      std::snprintf(text, sizeof text, "  %lld/%lld runs done, %.3g runs/s, ETA %.0f s\n",
                    static_cast<long long>(done), static_cast<long long>(total_), rate, eta);
      std::cerr << text << std::flush;
    }
  }

 private:
  std::int64_t base_, total_;
  bool quiet_, terminal_;
  std::chrono::steady_clock::time_point start_, last_log_{};
};

int run_study(const RunOptions& o, const Invocation& invocation) {
  const StudyStart started(invocation, o.file, StudyStart::Ranks::mpi);
  if (!started.input()) return exit_input_error;  // every rank read the same file and agrees
  const auto& mpi = started.mpi();
  const bool lead = started.lead();
  const auto& start_time = started.start_time();
  const io::StudyInput& input = *started.input();
  const study::Plan plan(input.study);
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  const double run_cost = study::estimated_run_seconds(input.base);
  if (lead) {
    std::printf("%s: %s\n", o.file.c_str(), input.base.title.c_str());
    std::printf("  plan: %lld design variants x %lld sea states x %lld realisations = %lld runs\n",
                static_cast<long long>(plan.designs()), static_cast<long long>(plan.sea_states()),
                static_cast<long long>(plan.realisations()), static_cast<long long>(plan.runs()));
    const double core_seconds = run_cost * static_cast<double>(plan.runs());
    std::printf("  estimated cost: %.3g s per run, %.3g core-hours; %.3g min on %d rank(s) x %d thread(s)\n",
                run_cost, core_seconds / 3600.0, core_seconds / 60.0 / (mpi.size() * threads), mpi.size(),
                threads);
    if (o.slice) {
      const auto first = o.slice->first(plan.runs()), end = o.slice->end(plan.runs());
      std::printf(
          "  slice %lld/%lld: runs %lld to %lld (%lld runs, %.3g min on %d rank(s) x %d thread(s))\n",
          static_cast<long long>(o.slice->index), static_cast<long long>(o.slice->count),
          static_cast<long long>(first), static_cast<long long>(end - 1), static_cast<long long>(end - first),
          run_cost * static_cast<double>(end - first) / 60.0 / (mpi.size() * threads), mpi.size(), threads);
    }
    std::fflush(stdout);
  }
  if (o.dry_run) return exit_ok;

  // Rank 0 owns the file; the others learn from it whether it opened and which runs are left.
  std::optional<io::StudyResults> results;
  std::vector<std::int64_t> pending;
  std::int64_t opened = 1;
  if (lead) {
    try {
      const auto final_path = std::filesystem::path(o.output);
      if (o.resume && std::filesystem::exists(final_path) &&
          !std::filesystem::exists(io::ResultsFile::partial_path_for(final_path))) {
        std::printf("  %s is complete already; nothing to resume\n", o.output.c_str());
        opened = 2;
      } else if (o.resume && std::filesystem::exists(io::ResultsFile::partial_path_for(final_path))) {
        results.emplace(io::StudyResults::resume(final_path, input, plan, o.slice));
        pending = results->pending_runs();
        std::printf("  resuming: %lld of %lld runs on disk, %zu to run\n",
                    static_cast<long long>(results->progress().done()), static_cast<long long>(plan.runs()),
                    pending.size());
      } else {
        const io::Provenance provenance{
            input.path, input.text, io::join_command_line(invocation.argc, invocation.argv), "", start_time,
            mpi.size(), threads};
        results.emplace(io::StudyResults::create(final_path, provenance, input, plan, o.slice));
        pending = results->pending_runs();
      }
    } catch (const io::ResultsError& e) {
      std::cerr << "seacable: error: " << e.what() << "\n";
      opened = 0;
    }
  }
  opened = mpi.broadcast(opened);
  if (opened == 0) return o.resume ? exit_input_error : exit_failure;
  if (opened == 2) {
    if (lead) print_study_summary(o.output, std::cout);
    return exit_ok;
  }
  pending = mpi.broadcast(std::move(pending));

  catch_stop_signals();
  const auto run = io::study_run_function(input, plan);
  std::vector<study::RunSpec> runs;
  runs.reserve(pending.size());
  for (const auto id : pending)
    runs.push_back(plan.run(id));

  const std::int64_t planned =
      o.slice ? o.slice->end(plan.runs()) - o.slice->first(plan.runs()) : plan.runs();
  Progress progress(lead && results ? results->progress().done() : 0, planned, o.quiet);
  study::ExecutorOptions options;
  options.threads = threads;
  options.stop_requested = [] { return stop_requested(); };
  options.on_progress = [&](std::int64_t done, std::int64_t) { progress.update(done, false); };
  std::int64_t in_frequency = 0, in_time = 0;  // which analysis gave each row (screening splits them)
  const study::RowSink sink = [&](std::size_t, const study::RunRow& row) {
    in_frequency += row.analysis == static_cast<std::int32_t>(study::RunAnalysis::frequency);
    in_time += row.analysis == static_cast<std::int32_t>(study::RunAnalysis::time);
    results->write(row);
  };
  const auto summary = study::execute(mpi, runs, run, sink, options);
  if (!lead) return exit_ok;
  progress.update(summary.completed, true);
  results->flush();
  std::printf("  %lld runs in %.3g s (%.3g runs/s); driver busy %.2g %% of the time\n",
              static_cast<long long>(summary.completed), summary.seconds,
              summary.seconds > 0 ? static_cast<double>(summary.completed) / summary.seconds : 0.0,
              summary.seconds > 0 ? 100.0 * summary.driver_seconds / summary.seconds : 0.0);
  if (input.base.simulation.analysis == model::Analysis::screen)
    std::printf("  screened (margin %g): %lld runs in the frequency domain, %lld in the time domain\n",
                input.base.simulation.screen_margin, static_cast<long long>(in_frequency),
                static_cast<long long>(in_time));
  if (summary.stopped) {
    std::printf("  stopped by a signal: %lld of %lld runs are on disk in %s; continue with --resume\n",
                static_cast<long long>(results->progress().done()), static_cast<long long>(planned),
                io::ResultsFile::partial_path_for(o.output).c_str());
    return exit_failure;
  }
  if (o.slice) {
    results->finish_slice();
    const auto& p = results->progress();
    std::printf(
        "  slice %lld/%lld complete: %lld ok, %lld failed, in %s\n"
        "  when every slice is complete: seacable merge %s SLICE_FILES... -o RESULTS.h5\n",
        static_cast<long long>(o.slice->index), static_cast<long long>(o.slice->count),
        static_cast<long long>(p.ok), static_cast<long long>(p.failed), o.output.c_str(), o.file.c_str());
    return p.ok == 0 && p.failed > 0 ? exit_failure : exit_ok;
  }
  results->finish(input, plan,
                  [&](const study::RunSpec& spec) { return io::rerun_with_series(input, plan, spec); });
  print_study_summary(o.output, std::cout);
  std::cout << "results: " << std::filesystem::absolute(o.output).string() << "\n";
  const auto& p = results->progress();
  return p.ok == 0 && p.failed > 0 ? exit_failure : exit_ok;
}

}  // namespace

Action add_run(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand(
      "run", "Run a study: every design variant, sea state and realisation, on all ranks and threads");
  auto options = std::make_shared<RunOptions>();
  command->add_option("study", options->file, "Study file (TOML): a model with a [study] table")->required();
  command->add_option("-o,--output", options->output, "Results file (.h5)");
  command->add_flag("--resume", options->resume,
                    "Continue an interrupted study from its .partial file, running only what is missing "
                    "(with no .partial, start afresh: a requeued job passes it every time)");
  command->add_flag("--dry-run", options->dry_run, "Print the plan and its estimated cost, run nothing");
  command->add_option("--threads", options->threads, "Worker threads per rank (default: OMP_NUM_THREADS)")
      ->check(CLI::Range(1, 4096));
  command->add_flag("-q,--quiet", options->quiet, "No progress display");
  auto slice_text = std::make_shared<std::string>();
  command->add_option("--slice", *slice_text,
                      "Run only the K-th of N equal blocks of the plan's runs (a job array's task), into its "
                      "own file; `seacable merge` joins the N files");
  return [options, invocation, slice_text]() -> int {
    if (options->output.empty() && !options->dry_run) {
      std::cerr << "seacable run: -o/--output is required (unless --dry-run)\n";
      return int{exit_input_error};
    }
    if (!slice_text->empty()) {
      options->slice = study::parse_slice(*slice_text);
      if (!options->slice) {
        std::cerr << "seacable run: --slice: '" << *slice_text
                  << "' is not K/N with whole numbers 1 <= K <= N (e.g. --slice 2/8)\n";
        return int{exit_input_error};
      }
    }
    return run_study(*options, invocation);
  };
}

}  // namespace seacable::cli
