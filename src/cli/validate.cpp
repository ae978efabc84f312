// SPDX-License-Identifier: MIT
// `seacable validate FILE...`: checks input files without running anything.
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"

namespace seacable::cli {

Action add_validate(CLI::App& app) {
  auto* command = app.add_subcommand("validate", "Check model files: exit 0 when all are valid, 2 otherwise");
  auto files = std::make_shared<std::vector<std::string>>();
  command->add_option("files", *files, "Model files (TOML)")->required();
  return [files] {
    int status = exit_ok;
    for (const auto& file : *files) {
      try {
        const auto input = io::load_model(file);
        std::cout << file << ": valid (" << input.model.lines.size() << " line"
                  << (input.model.lines.size() == 1 ? "" : "s") << ", " << input.model.points.size()
                  << " points, " << input.model.buoys.size() << " buoys)\n";
      } catch (const io::InputError& e) {
        std::cerr << e.diagnostics().text();
        status = exit_input_error;
      }
    }
    return status;
  };
}

}  // namespace seacable::cli
