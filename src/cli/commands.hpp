// SPDX-License-Identifier: MIT
// The seacable subcommands: each file under src/cli/ adds one to the application and only wires the library.
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace seacable::cli {

/// Exit statuses shared by every subcommand.
enum ExitStatus : int {
  exit_ok = 0,
  exit_failure = 1,      ///< the input was valid but the work failed (recorded in the results when possible)
  exit_input_error = 2,  ///< bad input or command line: nothing was written
};

/// What a subcommand does once the command line is parsed; returns an exit status.
using Action = std::function<int()>;

/// The full command line, for provenance.
struct Invocation {
  int argc = 0;
  char** argv = nullptr;
};

Action add_validate(CLI::App& app);
Action add_info(CLI::App& app, const Invocation& invocation);
Action add_simulate(CLI::App& app, const Invocation& invocation);
Action add_run(CLI::App& app, const Invocation& invocation);
Action add_merge(CLI::App& app, const Invocation& invocation);
Action add_envelope(CLI::App& app, const Invocation& invocation);
Action add_optimize(CLI::App& app, const Invocation& invocation);
Action add_modes(CLI::App& app, const Invocation& invocation);

}  // namespace seacable::cli
