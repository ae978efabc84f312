// SPDX-License-Identifier: MIT
// `seacable info`: facts about the program and its input format.
#include <iostream>

#include "commands.hpp"
#include "seacable/build_info.hpp"
#include "seacable/io/load_model.hpp"

namespace seacable::cli {

Action add_info(CLI::App& app, const Invocation&) {
  auto* command = app.add_subcommand("info", "Print facts about this build and its input format");
  auto keys = std::make_shared<bool>(false);
  command->add_flag("--input-keys", *keys, "Print the reference of every input key (Markdown)");
  return [keys] {
    if (*keys) {
      std::cout << io::input_reference_markdown();
      return exit_ok;
    }
    std::cout << "seacable " << version() << " (" << git_describe() << ")\n";
    return exit_ok;
  };
}

}  // namespace seacable::cli
