// SPDX-License-Identifier: MIT
// The seacable executable: parses the command line and runs one subcommand.
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "seacable/build_info.hpp"

int main(int argc, char** argv) {
  using namespace seacable::cli;
  CLI::App app{"seacable: Monte Carlo and parametric studies of marine cables (lifts, deployments, moorings)",
               "seacable"};
  app.set_version_flag("--version", std::string("seacable ") + std::string(seacable::version()) + " (" +
                                        std::string(seacable::git_describe()) + ")");
  app.require_subcommand(1);
  const Invocation invocation{argc, argv};
  std::vector<std::pair<CLI::App*, Action>> actions;
  const auto remember = [&](Action action) { actions.emplace_back(app.get_subcommands({}).back(), action); };
  remember(add_validate(app));
  remember(add_simulate(app, invocation));
  remember(add_run(app, invocation));
  remember(add_merge(app, invocation));
  remember(add_envelope(app, invocation));
  remember(add_modes(app, invocation));
  remember(add_optimize(app, invocation));
  remember(add_info(app, invocation));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);  // prints the message and the usage hint
    return exit_input_error;
  }
  try {
    for (const auto& [command, action] : actions)
      if (command->parsed()) return action();
  } catch (const std::exception& e) {
    std::cerr << "seacable: error: " << e.what() << "\n";
    return exit_failure;
  }
  return exit_failure;
}
