// SPDX-License-Identifier: MIT
// The journal of an envelope search: every finished run's row, appended round by round to NAME.journal
// next to the results file and synced, so that a search killed at any moment resumes to the same answer
// (the search is deterministic: replayed from the journal's rows it takes the same steps, and runs only
// what is missing). Removed once NAME is complete.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "seacable/study/run_row.hpp"

namespace seacable::io {

class EnvelopeJournal {
 public:
  /// Starts a new journal for the results file `output` (replacing a stale one), or with `resume`
  /// reopens the existing one, which must carry `digest` (else ResultsError: another study wrote it).
  /// With `resume` and no journal, starts afresh.
  EnvelopeJournal(const std::filesystem::path& output, const std::string& digest, bool resume);
  EnvelopeJournal(const EnvelopeJournal&) = delete;
  EnvelopeJournal& operator=(const EnvelopeJournal&) = delete;
  ~EnvelopeJournal();

  /// The rows found on resume (a torn last row, from a kill while writing, is dropped).
  [[nodiscard]] const std::vector<study::RunRow>& recovered() const noexcept { return recovered_; }
  /// Appends the rows and syncs them to disk.
  void append(std::span<const study::RunRow> rows);
  /// Deletes the journal (the search's results file is complete).
  void remove();

  [[nodiscard]] static std::filesystem::path path_for(const std::filesystem::path& output);

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::vector<study::RunRow> recovered_;
};

}  // namespace seacable::io
