// SPDX-License-Identifier: MIT
// SIGTERM (a Slurm time limit, a requeue) and SIGINT (Ctrl-C) as a request to stop cleanly: the long
// commands (run, envelope) start no new run once it is set, flush what is done and say how to resume.
#pragma once

namespace seacable::cli {

/// Installs the handlers for SIGTERM and SIGINT; from then on a signal sets the request.
void catch_stop_signals();
/// Whether a stop was requested (async-signal-safe to set, cheap to poll from any thread).
[[nodiscard]] bool stop_requested();

}  // namespace seacable::cli
