// SPDX-License-Identifier: MIT
// `seacable optimize STUDY -o opt.h5`: NLopt over a study's [optimize] variables, every evaluation all
// its sea states x realisations on all ranks and threads, several starts at once; journaled, resumable.
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <map>
#include <optional>

#include "commands.hpp"
#include "journal_start.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/envelope_journal.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/optimize_results.hpp"
#include "seacable/io/optimize_runs.hpp"
#include "seacable/io/results_error.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/study/parallel.hpp"
#include "seacable/study/run_case.hpp"
#include "stop_signal.hpp"
#include "study_start.hpp"

namespace seacable::cli {
namespace {

struct OptimizeOptions {
  std::string file, output;
  bool dry_run = false, quiet = false, resume = false;
  int threads = 0;
};

void print_plan(const optimize::Settings& s, double run_cost, int ranks, int threads) {
  const auto& p = s.problem;
  const auto per = static_cast<std::int64_t>(s.sea_state_weights.size()) * s.realisations;
  const auto tasks = s.designs * p.starts;
  std::printf("  optimize: %s", p.algorithm.c_str());
  if (!p.local_algorithm.empty()) std::printf(" + %s", p.local_algorithm.c_str());
  std::printf(" over %zu variables; %lld design(s) x %lld start(s) run at once\n", p.variables.size(),
              static_cast<long long>(s.designs), static_cast<long long>(p.starts));
  for (const auto& v : p.variables)
    std::printf("    %s in [%g, %g]\n", v.path.c_str(), v.low, v.high);
  // The designs are the discrete cases x the study's design variants, the case slowest.
  for (std::size_t c = 0; c < p.cases.size(); ++c) {
    std::printf("    case %zu \"%s\": designs %lld..%lld", c, p.cases[c].name.c_str(),
                static_cast<long long>(c) * s.designs / static_cast<long long>(p.cases.size()),
                (static_cast<long long>(c) + 1) * s.designs / static_cast<long long>(p.cases.size()) - 1);
    if (!p.cases[c].removed_buoys.empty()) {
      std::printf(", without");
      for (const auto& b : p.cases[c].removed_buoys)
        std::printf(" %s", b.c_str());
    }
    std::printf("\n");
  }
  std::printf("  %s\n", optimize::describe(p.objective).c_str());
  for (std::size_t k = 0; k < p.constraints.size(); ++k)
    std::printf("  constraint %c: %s\n", static_cast<char>('a' + k),
                optimize::describe(p.constraints[k]).c_str());
  const auto most = tasks * p.stopping.max_evaluations * per;
  std::printf(
      "  an evaluation: %zu sea states x %lld realisations = %lld runs; at most %lld evaluations per start: "
      "%lld runs,\n  at most %.3g min on %d rank(s) x %d thread(s) (%.3g s per run)\n",
      s.sea_state_weights.size(), static_cast<long long>(s.realisations), static_cast<long long>(per),
      static_cast<long long>(p.stopping.max_evaluations), static_cast<long long>(most),
      run_cost * static_cast<double>(most) / 60.0 / (ranks * threads), ranks, threads, run_cost);
  std::fflush(stdout);
}

int run_optimize(const OptimizeOptions& o, const Invocation& invocation) {
  const StudyStart started(invocation, o.file, StudyStart::Ranks::mpi);
  if (!started.input()) return exit_input_error;
  const study::MpiSession& mpi = started.mpi();
  const bool lead = started.lead();
  const auto& start_time = started.start_time();
  const io::StudyInput& input = *started.input();
  if (!input.optimize) {
    if (lead)
      std::cerr << o.file
                << ":1: expected an [optimize] table ([[optimize.variables]], [optimize.objective]) "
                << "for `seacable optimize`; docs/optimization.md\n";
    return exit_input_error;
  }
  const study::Plan plan(input.study);
  const auto settings = io::optimize_settings(input, plan);
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  if (lead) {
    std::printf("%s: %s\n", o.file.c_str(), input.base.title.c_str());
    print_plan(settings, study::estimated_run_seconds(input.base), mpi.size(), threads);
  }
  if (o.dry_run) return exit_ok;

  // Rank 0 keeps the journal (the run rows, as the envelope's); every rank learns what it holds. An
  // envelope's journal must not be replayed here, nor the other way round: the last hex digit of the
  // digest becomes a letter no digest has.
  std::string digest = io::study_digest(input, plan);
  digest.back() = 'o';
  std::optional<io::EnvelopeJournal> journal;
  const auto opened = start_journal(mpi, o.output, digest, o.resume, journal);
  if (opened.outcome == JournalStart::Outcome::failed) return o.resume ? exit_input_error : exit_failure;
  if (opened.outcome == JournalStart::Outcome::complete) {
    if (lead) {
      std::printf("  %s is complete already; nothing to resume\n\n", o.output.c_str());
      io::print_optimization_table(o.output, std::cout);
    }
    return exit_ok;
  }
  std::map<std::int64_t, study::RunRow> journalled;
  for (const auto& row : opened.rows)
    journalled[row.run_id] = row;

  catch_stop_signals();
  study::ExecutorOptions options;
  options.threads = threads;
  options.stop_requested = [] { return stop_requested(); };
  const auto start = std::chrono::steady_clock::now();
  const optimize::RoundReport report = [&](const optimize::Result& r, std::int64_t round, std::int64_t n) {
    if (!lead || o.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::int64_t feasible = 0, failed = 0, best = -1;
    for (const auto& e : r.history) {
      feasible += e.feasible, failed += e.failed;
      if (e.feasible &&
          (best < 0 || (settings.problem.objective.goal == optimize::Goal::minimise
                            ? e.objective < r.history[static_cast<std::size_t>(best)].objective
                            : e.objective > r.history[static_cast<std::size_t>(best)].objective)))
        best = e.index;
    }
    std::fprintf(stderr,
                 "  round %lld: %lld evaluations; %zu in all (%lld feasible, %lld failed), best %s; %.1f s\n",
                 static_cast<long long>(round), static_cast<long long>(n), r.history.size(),
                 static_cast<long long>(feasible), static_cast<long long>(failed),
                 best >= 0 ? std::to_string(r.history[static_cast<std::size_t>(best)].objective).c_str()
                           : "none feasible",
                 elapsed);
  };
  // A run already in the journal is its row there: the optimisation is deterministic, so the replayed
  // rows take NLopt through the same points, and only what is missing runs.
  const auto simulate = io::optimize_run_function(input, plan);
  const optimize::PointRun run = [&](const optimize::Point& p, const study::RunSpec& spec,
                                     const std::atomic<bool>& cancel) {
    if (const auto it = journalled.find(spec.run_id);
        it != journalled.end() && it->second.case_id == spec.case_id && it->second.design == spec.design &&
        it->second.sea_state == spec.sea_state && it->second.realisation == spec.realisation)
      return it->second;
    return simulate(p, spec, cancel);
  };
  std::int64_t in_frequency = 0, in_time = 0;  // which analysis gave each row (screening splits them)
  const optimize::RowsReport keep = [&](std::span<const study::RunRow> rows) {
    for (const auto& r : rows) {
      in_frequency += r.analysis == static_cast<std::int32_t>(study::RunAnalysis::frequency);
      in_time += r.analysis == static_cast<std::int32_t>(study::RunAnalysis::time);
    }
    if (!journal) return;
    std::vector<study::RunRow> fresh;
    for (const auto& r : rows)
      if (r.status != static_cast<std::int32_t>(study::RunState::pending) && !journalled.contains(r.run_id))
        fresh.push_back(r);
    journal->append(fresh);
  };
  const auto result = optimize::run(mpi, settings, run, options, report, keep);
  if (!lead) return exit_ok;
  if (result.stopped) {
    std::printf(
        "  stopped by a signal after %lld rounds; the finished runs are in %s: continue with --resume\n",
        static_cast<long long>(result.rounds), io::EnvelopeJournal::path_for(o.output).c_str());
    return exit_failure;
  }
  const io::Provenance provenance{
      input.path, input.text, io::join_command_line(invocation.argc, invocation.argv), "", start_time,
      mpi.size(), threads};
  try {
    io::write_optimize_results(o.output, provenance, input, settings, result);
  } catch (const io::ResultsError& e) {
    std::cerr << "seacable: error: " << e.what() << "\n";
    return exit_failure;
  }
  journal->remove();
  std::cout << "\n";
  io::print_optimization_table(o.output, std::cout);
  std::cout << "results: " << std::filesystem::absolute(o.output).string() << "\n";
  if (input.base.simulation.analysis == model::Analysis::screen)
    std::printf("screened (margin %g): %lld runs in the frequency domain, %lld in the time domain\n",
                input.base.simulation.screen_margin, static_cast<long long>(in_frequency),
                static_cast<long long>(in_time));
  return result.best >= 0 && result.history[static_cast<std::size_t>(result.best)].feasible ? exit_ok
                                                                                            : exit_failure;
}

}  // namespace

Action add_optimize(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand(
      "optimize",
      "Optimise a study's [optimize] variables with NLopt: every evaluation all its sea states x "
      "realisations on all ranks and threads, several starts at once");
  auto options = std::make_shared<OptimizeOptions>();
  command->add_option("study", options->file, "Study file (TOML) with [study] and [optimize] tables")
      ->required();
  command->add_option("-o,--output", options->output, "Results file (.h5)");
  command->add_flag("--resume", options->resume,
                    "Continue a killed or stopped optimisation from its NAME.journal, running only what is "
                    "missing (with no journal, start afresh)");
  command->add_flag("--dry-run", options->dry_run,
                    "Print the optimisation's size and cost bound, run nothing");
  command->add_option("--threads", options->threads, "Worker threads per rank (default: OMP_NUM_THREADS)")
      ->check(CLI::Range(1, 4096));
  command->add_flag("-q,--quiet", options->quiet, "No progress lines");
  return [options, invocation]() -> int {
    if (options->output.empty() && !options->dry_run) {
      std::cerr << "seacable optimize: -o/--output is required (unless --dry-run)\n";
      return int{exit_input_error};
    }
    return run_optimize(*options, invocation);
  };
}

}  // namespace seacable::cli
