// SPDX-License-Identifier: MIT
// `seacable validate FILE...`: checks input files without running anything.
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "seacable/io/diagnostics.hpp"
#include "seacable/io/load_model.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/plan.hpp"

namespace seacable::cli {
namespace {

bool is_study(const std::string& text) {
  try {
    return io::has_study_table(text);
  } catch (const std::exception&) {
    return false;  // not TOML: load_model says where
  }
}

}  // namespace

Action add_validate(CLI::App& app) {
  auto* command =
      app.add_subcommand("validate", "Check model and study files: exit 0 when all are valid, 2 otherwise");
  auto files = std::make_shared<std::vector<std::string>>();
  command->add_option("files", *files, "Model files (TOML)")->required();
  return [files] {
    int status = exit_ok;
    for (const auto& file : *files) {
      try {
        if (const auto text = io::read_input_file(file); is_study(text)) {
          const auto input = io::load_study(file);
          const study::Plan plan(input.study);
          std::cout << file << ": valid study (" << plan.designs() << " design variants x "
                    << plan.sea_states() << " sea states x " << plan.realisations()
                    << " realisations = " << plan.runs() << " runs";
          if (const auto& e = input.envelope)
            std::cout << "; an envelope of "
                      << plan.designs() * static_cast<std::int64_t>(e->tp.size() * e->headings.size())
                      << " cells x " << envelope::hs_levels(*e).size() << " Hs levels, " << e->criteria.size()
                      << " criteria";
          std::cout << ")\n";
          continue;
        }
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
