// SPDX-License-Identifier: MIT
#include "journal_start.hpp"

#include <cstdio>
#include <cstring>
#include <iostream>

#include "seacable/io/results_error.hpp"

namespace seacable::cli {

JournalStart start_journal(const study::MpiSession& mpi, const std::filesystem::path& output,
                           const std::string& digest, bool resume,
                           std::optional<io::EnvelopeJournal>& journal) {
  JournalStart start;
  std::int64_t outcome = 0;  // JournalStart::Outcome, as broadcast
  std::vector<std::int64_t> words;
  static_assert(sizeof(study::RunRow) % sizeof(std::int64_t) == 0, "rows travel as 64-bit words");
  if (mpi.rank() == 0) {
    if (resume && std::filesystem::exists(output) &&
        !std::filesystem::exists(io::EnvelopeJournal::path_for(output))) {
      outcome = static_cast<std::int64_t>(JournalStart::Outcome::complete);
    } else {
      try {
        journal.emplace(output, digest, resume);
        const auto& rows = journal->recovered();
        words.resize(rows.size() * sizeof(study::RunRow) / sizeof(std::int64_t));
        if (!rows.empty()) std::memcpy(words.data(), rows.data(), rows.size() * sizeof(study::RunRow));
        if (resume)
          std::printf("  resuming: %zu runs in %s\n", rows.size(),
                      io::EnvelopeJournal::path_for(output).c_str());
      } catch (const io::ResultsError& e) {
        std::cerr << "seacable: error: " << e.what() << "\n";
        outcome = static_cast<std::int64_t>(JournalStart::Outcome::failed);
      }
    }
  }
  start.outcome = static_cast<JournalStart::Outcome>(mpi.broadcast(outcome));
  if (start.outcome != JournalStart::Outcome::opened) return start;
  words = mpi.broadcast(std::move(words));
  const auto* bytes = reinterpret_cast<const char*>(words.data());
  start.rows.resize(words.size() * sizeof(std::int64_t) / sizeof(study::RunRow));
  for (std::size_t i = 0; i < start.rows.size(); ++i)
    std::memcpy(&start.rows[i], bytes + i * sizeof(study::RunRow), sizeof(study::RunRow));
  return start;
}

}  // namespace seacable::cli
