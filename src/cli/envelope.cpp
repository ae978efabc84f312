// SPDX-License-Identifier: MIT
// `seacable envelope STUDY -o env.h5`: the limiting Hs per design variant, heading and Tp, searched on all
// ranks and threads; the table an engineer hands to a warranty surveyor at the end.
#include <omp.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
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
#include "seacable/io/envelope_results.hpp"
#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/results_error.hpp"
#include "seacable/io/study_results.hpp"
#include "seacable/study/parallel.hpp"
#include "seacable/study/run_case.hpp"
#include "stop_signal.hpp"
#include "study_start.hpp"

namespace seacable::cli {
namespace {

struct EnvelopeOptions {
  std::string file, output;
  bool dry_run = false, quiet = false, full_grid = false, resume = false;
  int threads = 0;
};

void print_plan(const envelope::SearchSettings& s, double run_cost, int ranks, int threads) {
  const auto& e = s.envelope;
  const auto levels = envelope::hs_levels(e);
  const auto cells = s.designs * static_cast<std::int64_t>(e.tp.size() * e.headings.size());
  const auto n = static_cast<double>(levels.size());
  // Bisection over n levels evaluates ceil(log2(n + 1)) of them in each cell.
  const auto evaluations = static_cast<std::int64_t>(std::ceil(std::log2(n + 1)));
  const auto low = cells * evaluations * e.realisations_first,
             high = cells * evaluations * e.realisations_max;
  const auto grid = cells * static_cast<std::int64_t>(levels.size()) * e.realisations_first;
  std::printf(
      "  envelope: %lld design variants x %zu headings x %zu peak periods = %lld cells; Hs %g to %g m "
      "in %zu levels\n",
      static_cast<long long>(s.designs), e.headings.size(), e.tp.size(), static_cast<long long>(cells),
      e.hs_min, e.hs_max, levels.size());
  std::printf(
      "  %lld sea states per cell (bisection), %lld to %lld realisations each: %lld to %lld runs "
      "(a full Hs grid: %lld)\n",
      static_cast<long long>(evaluations), static_cast<long long>(e.realisations_first),
      static_cast<long long>(e.realisations_max), static_cast<long long>(low), static_cast<long long>(high),
      static_cast<long long>(grid));
  std::printf("  estimated cost: %.3g s per run; %.3g to %.3g min on %d rank(s) x %d thread(s)\n", run_cost,
              run_cost * static_cast<double>(low) / 60.0 / (ranks * threads),
              run_cost * static_cast<double>(high) / 60.0 / (ranks * threads), ranks, threads);
  for (std::size_t k = 0; k < e.criteria.size(); ++k)
    std::printf("  criterion %c: %s\n", static_cast<char>('a' + k),
                envelope::describe(e.criteria[k]).c_str());
  std::fflush(stdout);
}

int run_envelope(const EnvelopeOptions& o, const Invocation& invocation) {
  const StudyStart started(invocation, o.file, StudyStart::Ranks::mpi);
  if (!started.input()) return exit_input_error;  // every rank read the same file and agrees
  const auto& mpi = started.mpi();
  const bool lead = started.lead();
  const auto& start_time = started.start_time();
  const io::StudyInput& input = *started.input();
  if (!input.envelope) {
    if (lead)
      std::cerr << o.file
                << ":1: expected an [envelope] table (tp, hs_range, hs_step, [[envelope.criteria]]) "
                << "for `seacable envelope`; docs/envelope.md\n";
    return exit_input_error;
  }
  const study::Plan plan(input.study);
  auto settings = io::envelope_settings(input, plan);
  settings.full_grid = o.full_grid;
  const int threads = o.threads > 0 ? o.threads : omp_get_max_threads();
  if (lead) {
    std::printf("%s: %s\n", o.file.c_str(), input.base.title.c_str());
    print_plan(settings, study::estimated_run_seconds(input.base), mpi.size(), threads);
  }
  if (o.dry_run) return exit_ok;

  // Rank 0 keeps the journal; every rank learns what it holds, to replay it. The grid numbers its sea
  // states otherwise than the search: its journal must not be replayed by a search, nor the other way
  // round (a digest is hex, so a 'g' cannot occur in the search's).
  std::string digest = io::study_digest(input, plan);
  if (o.full_grid) digest.back() = 'g';
  std::optional<io::EnvelopeJournal> journal;
  const auto opened = start_journal(mpi, o.output, digest, o.resume, journal);
  if (opened.outcome == JournalStart::Outcome::failed) return o.resume ? exit_input_error : exit_failure;
  if (opened.outcome == JournalStart::Outcome::complete) {
    if (lead) {
      std::printf("  %s is complete already; nothing to resume\n\n", o.output.c_str());
      io::print_envelope_table(o.output, std::cout);
    }
    return exit_ok;
  }
  std::map<std::pair<std::int64_t, std::int64_t>, study::RunRow> journalled;
  for (const auto& row : opened.rows)
    journalled[{row.case_id, row.realisation}] = row;

  catch_stop_signals();
  study::ExecutorOptions options;
  options.threads = threads;
  options.stop_requested = [] { return stop_requested(); };
  const auto start = std::chrono::steady_clock::now();
  std::int64_t total = 0, in_time = 0;
  const bool screen = input.base.simulation.analysis == model::Analysis::screen;
  const envelope::RoundReport report = [&](std::int64_t round, std::int64_t runs, std::int64_t open) {
    total += runs;
    if (!lead || o.quiet) return;
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::fprintf(stderr, "  round %lld: %lld runs in %lld open cells; %lld runs in %.1f s (%.3g runs/s)",
                 static_cast<long long>(round), static_cast<long long>(runs), static_cast<long long>(open),
                 static_cast<long long>(total), elapsed,
                 elapsed > 0 ? static_cast<double>(total) / elapsed : 0.0);
    if (screen) std::fprintf(stderr, "; %lld in the time domain", static_cast<long long>(in_time));
    std::fprintf(stderr, "\n");
  };
  // A run already in the journal is its row there: the search is deterministic, so replaying the rows
  // takes it through the same rounds, and only what is missing runs.
  const auto simulate = io::envelope_run_function(input, plan);
  const envelope::SeaStateRun run = [&](const envelope::SeaStateQuery& q, const study::RunSpec& spec,
                                        const std::atomic<bool>& cancel) {
    if (const auto it = journalled.find({spec.case_id, spec.realisation});
        it != journalled.end() && it->second.design == spec.design && it->second.sea_state == spec.sea_state)
      return it->second;
    return simulate(q, spec, cancel);
  };
  const envelope::RowsReport keep = [&](std::span<const study::RunRow> rows) {
    for (const auto& r : rows)
      in_time += r.analysis == static_cast<std::int32_t>(study::RunAnalysis::time);
    if (!journal) return;
    std::vector<study::RunRow> fresh;
    for (const auto& r : rows)
      if (r.status != static_cast<std::int32_t>(study::RunState::pending) &&
          !journalled.contains({r.case_id, r.realisation}))
        fresh.push_back(r);
    journal->append(fresh);
  };
  const auto result = envelope::search(mpi, settings, run, options, report, keep);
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
    io::write_envelope_results(o.output, provenance, input, plan, settings, result);
  } catch (const io::ResultsError& e) {
    std::cerr << "seacable: error: " << e.what() << "\n";
    return exit_failure;
  }
  journal->remove();
  std::cout << "\n";
  io::print_envelope_table(o.output, std::cout);
  std::cout << "results: " << std::filesystem::absolute(o.output).string() << "\n";
  std::int64_t ok = 0, frequency_runs = 0, time_runs = 0;
  for (const auto& st : result.sea_states) {
    ok += st.runs_ok;
    for (const auto& r : st.runs) {
      frequency_runs += r.analysis == static_cast<std::int32_t>(study::RunAnalysis::frequency);
      time_runs += r.analysis == static_cast<std::int32_t>(study::RunAnalysis::time);
    }
  }
  if (screen)
    std::printf("screened (margin %g): %lld runs in the frequency domain, %lld in the time domain\n",
                input.base.simulation.screen_margin, static_cast<long long>(frequency_runs),
                static_cast<long long>(time_runs));
  return ok == 0 ? exit_failure : exit_ok;
}

}  // namespace

Action add_envelope(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand(
      "envelope",
      "Search the operability envelope of a study's [envelope]: the limiting Hs per design variant, "
      "wave heading and peak period, on all ranks and threads");
  auto options = std::make_shared<EnvelopeOptions>();
  command->add_option("study", options->file, "Study file (TOML) with [study] and [envelope] tables")
      ->required();
  command->add_option("-o,--output", options->output, "Results file (.h5)");
  command->add_flag("--resume", options->resume,
                    "Continue a killed or stopped search from its NAME.journal, running only what is missing "
                    "(with no journal, start afresh)");
  command->add_flag("--dry-run", options->dry_run, "Print the search's size and estimated cost, run nothing");
  command->add_option("--threads", options->threads, "Worker threads per rank (default: OMP_NUM_THREADS)")
      ->check(CLI::Range(1, 4096));
  command->add_flag("-q,--quiet", options->quiet, "No progress lines");
  command->add_flag("--full-grid", options->full_grid,
                    "Evaluate every Hs level of every cell instead of bisecting: the brute-force reference");
  return [options, invocation]() -> int {
    if (options->output.empty() && !options->dry_run) {
      std::cerr << "seacable envelope: -o/--output is required (unless --dry-run)\n";
      return int{exit_input_error};
    }
    return run_envelope(*options, invocation);
  };
}

}  // namespace seacable::cli
