// SPDX-License-Identifier: MIT
// `seacable merge STUDY SLICE.h5... -o results.h5`: the files of a study's slices (a job array's tasks,
// `seacable run --slice K/N`) joined into the results file of the whole study, with its case statistics.
#include <filesystem>
#include <iostream>

#include "commands.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/io/results_error.hpp"
#include "seacable/io/study_merge.hpp"
#include "seacable/io/study_runs.hpp"
#include "study_start.hpp"
#include "study_summary.hpp"

namespace seacable::cli {
namespace {

struct MergeOptions {
  std::string study;
  std::vector<std::string> slices;
  std::string output;
  bool quiet = false;
};

int merge(const MergeOptions& o, const Invocation& invocation) {
  const StudyStart started(invocation, o.study, StudyStart::Ranks::serial);
  if (!started.input()) return exit_input_error;
  const io::StudyInput& input = *started.input();
  const study::Plan plan(input.study);
  const io::Provenance provenance{
      input.path, input.text,           io::join_command_line(invocation.argc, invocation.argv),
      "",         started.start_time(), 1,
      1};
  std::optional<io::StudyResults> results;
  try {
    results.emplace(io::merge_slices(o.output, provenance, input, plan,
                                     std::vector<std::filesystem::path>(o.slices.begin(), o.slices.end())));
  } catch (const io::ResultsError& e) {
    std::cerr << "seacable merge: " << e.what() << "\n";
    return exit_input_error;  // checked before anything is written
  }
  // The kept time series are run again here, as a study's end does: a run is deterministic.
  results->finish(input, plan,
                  [&](const study::RunSpec& spec) { return io::rerun_with_series(input, plan, spec); });
  if (!o.quiet) print_study_summary(o.output, std::cout);
  std::cout << "results: " << std::filesystem::absolute(o.output).string() << "\n";
  const auto& p = results->progress();
  return p.ok == 0 && p.failed > 0 ? exit_failure : exit_ok;
}

}  // namespace

Action add_merge(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand(
      "merge",
      "Join the files of a study's slices (run --slice K/N) into the results file of the whole study");
  auto options = std::make_shared<MergeOptions>();
  command->add_option("study", options->study, "The study file the slices ran (TOML)")->required();
  command->add_option("slices", options->slices, "The slice files (.h5), one per slice 1..N, in any order")
      ->required();
  command->add_option("-o,--output", options->output, "Results file of the whole study (.h5)")->required();
  command->add_flag("-q,--quiet", options->quiet, "No summary table");
  return [options, invocation]() -> int { return merge(*options, invocation); };
}

}  // namespace seacable::cli
