// SPDX-License-Identifier: MIT
// `seacable modes CASE [-n N | --band FMIN FMAX] [-o out.h5]`: natural frequencies and mode shapes of a
// model linearised about its static equilibrium.
#include "seacable/frequency/modes.hpp"

#include <omp.h>

#include <exception>
#include <filesystem>
#include <iostream>
#include <optional>

#include "commands.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/io/modes_results.hpp"
#include "seacable/io/results_file.hpp"

namespace seacable::cli {

Action add_modes(CLI::App& app, const Invocation& invocation) {
  auto* command = app.add_subcommand(
      "modes", "Natural frequencies and mode shapes of a model about its static equilibrium");
  struct Options {
    std::string file;
    int count = 10;
    std::vector<double> band;
    std::optional<std::string> output;
  };
  auto options = std::make_shared<Options>();
  command->add_option("case", options->file, "Model file (TOML)")->required();
  command->add_option("-n,--count", options->count, "The lowest N modes (default 10)")
      ->check(CLI::PositiveNumber);
  command->add_option("--band", options->band, "Only the modes with FMIN <= f <= FMAX [Hz]")
      ->expected(2)
      ->excludes("--count");
  command->add_option("-o,--output", options->output, "Also write the modes to this results file (.h5)");
  return [options, invocation] {
    const auto start = io::utc_now_iso8601();
    if (!options->band.empty() && !(options->band[0] >= 0.0 && options->band[1] > options->band[0])) {
      std::cerr << "seacable modes: --band needs 0 <= FMIN < FMAX [Hz]\n";
      return int{exit_input_error};
    }
    io::ModelInput input;
    try {
      input = io::load_model(options->file);
    } catch (const io::InputError& e) {
      std::cerr << e.diagnostics().text();
      return int{exit_input_error};
    }
    std::cout << options->file << ": " << input.model.title << "\n";
    frequency::ModeSelection selection{.count = options->count};
    if (!options->band.empty()) selection.band = std::pair{options->band[0], options->band[1]};
    frequency::LinearModel lm;
    std::vector<frequency::Mode> modes;
    try {
      lm = frequency::linearise(input.model);
      modes = frequency::natural_modes(lm, selection);
    } catch (const std::exception& e) {
      std::cerr << "seacable modes: " << e.what() << "\n";
      return int{exit_failure};
    }
    std::cout << "  static equilibrium in " << lm.statics.iterations << " iterations; " << lm.free_count()
              << " free nodes, " << modes.size() << " modes\n";
    io::print_modes(modes, std::cout);
    if (options->output) {
      io::ResultsFile results(
          *options->output, {input.path, input.text, io::join_command_line(invocation.argc, invocation.argv),
                             "", start, 1, omp_get_max_threads()});
      io::write_modes(results.root(), lm, modes);
      results.commit();
      std::cout << "results: " << std::filesystem::absolute(*options->output).string() << "\n";
    }
    return int{exit_ok};
  };
}

}  // namespace seacable::cli
