// SPDX-License-Identifier: MIT
// A study command's start: ranks, start time, the study file read once with its faults printed once.
#include "study_start.hpp"

#include <iostream>

#include "seacable/io/diagnostics.hpp"
#include "seacable/io/provenance.hpp"

namespace seacable::cli {

StudyStart::StudyStart(const Invocation& invocation, const std::string& file, Ranks ranks)
    : argc_(invocation.argc), argv_(invocation.argv) {
  if (ranks == Ranks::mpi)
    mpi_.emplace(argc_, argv_);
  else
    mpi_.emplace();
  start_time_ = io::utc_now_iso8601();
  try {
    input_ = io::load_study(file);
  } catch (const io::InputError& e) {
    if (lead()) std::cerr << e.diagnostics().text();
  }
}

}  // namespace seacable::cli
