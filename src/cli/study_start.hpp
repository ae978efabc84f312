// SPDX-License-Identifier: MIT
// The start every command that reads a study file shares: its ranks (MPI, or one process), the UTC start
// time for provenance, and the study read with its faults printed once.
#pragma once

#include <optional>
#include <string>

#include "commands.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/parallel.hpp"

namespace seacable::cli {

class StudyStart {
 public:
  enum class Ranks {
    mpi,    ///< MPI is initialised from the command line (run, envelope)
    serial  ///< one process, MPI untouched (merge)
  };

  /// Starts the ranks, notes the time, reads `file`; on an input error the lead rank prints the
  /// diagnostics (every rank read the same file and agrees) and input() is empty.
  StudyStart(const Invocation& invocation, const std::string& file, Ranks ranks);

  [[nodiscard]] const study::MpiSession& mpi() const noexcept { return *mpi_; }
  [[nodiscard]] bool lead() const noexcept { return mpi_->rank() == 0; }
  [[nodiscard]] const std::string& start_time() const noexcept { return start_time_; }
  /// The study, or nothing after an input error: the command then exits with exit_input_error.
  [[nodiscard]] const std::optional<io::StudyInput>& input() const noexcept { return input_; }

 private:
  int argc_;
  char** argv_;
  std::optional<study::MpiSession> mpi_;
  std::string start_time_;
  std::optional<io::StudyInput> input_;
};

}  // namespace seacable::cli
