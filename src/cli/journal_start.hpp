// SPDX-License-Identifier: MIT
// The start that the commands replaying a journal of run rows share (envelope, optimize): the lead rank
// opens NAME.journal, and every rank learns the rows it holds, to replay them.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "seacable/io/envelope_journal.hpp"
#include "seacable/study/parallel.hpp"
#include "seacable/study/run_row.hpp"

namespace seacable::cli {

struct JournalStart {
  enum class Outcome {
    opened,    ///< go on: `rows` holds what the journal had (nothing when fresh)
    complete,  ///< --resume of a results file already finished: nothing to run
    failed     ///< the journal could not be opened (the lead rank printed why)
  };
  Outcome outcome = Outcome::opened;
  std::vector<study::RunRow> rows;  ///< on every rank
};

/// Opens the journal of `output` into `journal` on the lead rank (`digest` marks whose it is: another
/// command's or study's journal is refused) and broadcasts its rows to every rank.
[[nodiscard]] JournalStart start_journal(const study::MpiSession& mpi, const std::filesystem::path& output,
                                         const std::string& digest, bool resume,
                                         std::optional<io::EnvelopeJournal>& journal);

}  // namespace seacable::cli
