// SPDX-License-Identifier: MIT
// What produced a results file (input, command, host, times, parallelism), and helpers to capture it.
#pragma once

#include <string>

namespace seacable::io {

/// The provenance written as attributes on the root of every results file (docs/results-format.md).
struct Provenance {
  std::string input_path;      ///< the study file as given on the command line
  std::string input_text;      ///< its full text, so the file alone reproduces the study
  std::string command_line;    ///< e.g. join_command_line(argc, argv)
  std::string host;            ///< empty: host_name() of the writing process
  std::string start_time_utc;  ///< ISO 8601 UTC; empty: utc_now_iso8601() when the file is created
  int mpi_ranks = 1;           ///< ranks that computed the runs, >= 1
  int threads = 1;             ///< threads per rank, >= 1
};

/// The current UTC time to the second, e.g. "2026-12-12T18:04:05Z".
std::string utc_now_iso8601();

/// This machine's host name, or "unknown" if the system will not tell.
std::string host_name();

/// The command line as one string that a POSIX shell would split back into the same arguments: arguments
/// holding spaces, quotes or other shell characters are single-quoted. Takes main's `char** argv` as is.
std::string join_command_line(int argc, const char* const* argv);

}  // namespace seacable::io
