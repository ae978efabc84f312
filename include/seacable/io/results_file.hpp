// SPDX-License-Identifier: MIT
// The results file of a study: written as NAME.partial with provenance, renamed to NAME only when complete.
#pragma once

#include <filesystem>
#include <optional>

#include "seacable/io/hdf5/file.hpp"
#include "seacable/io/provenance.hpp"
#include "seacable/io/results_error.hpp"

namespace seacable::io {

/// A results file under construction. While the study runs, everything goes to `NAME.partial`; commit()
/// stamps the end time, flushes, closes and renames it to NAME in one atomic step, so a file under the
/// final name is always complete. Destroyed without commit (an exception, a failed run), the `.partial`
/// stays on disk with every row flushed so far; an existing NAME is never touched before commit.
/// Like the whole HDF5 layer, use it from one thread at a time (the study writes from one rank).
///
///   io::ResultsFile results("results.h5", provenance);
///   auto runs = results.root().create_table("runs", run_type);   // hdf5::Table<RunRow>
///   runs.append(batch); results.flush();                          // after each streamed batch
///   results.commit();
class ResultsFile {
 public:
  /// Creates `final_path` + ".partial" (replacing a stale one) and writes the provenance attributes.
  /// The directory must exist; mpi_ranks and threads must be >= 1. Throws ResultsError.
  ResultsFile(std::filesystem::path final_path, const Provenance& provenance);
  /// Staged creation, for a file that is resumed from its `.partial`: the file is created as
  /// `NAME.partial.new`, and only publish() (after the caller has laid out what a resume reads) flushes it
  /// and renames it to `NAME.partial`. A kill before that leaves no `.partial` that a resume would find
  /// half laid out (HDF5 flushes its metadata in no fixed order), only a `.partial.new` that the next
  /// creation replaces.
  struct Staged {};
  ResultsFile(std::filesystem::path final_path, const Provenance& provenance, Staged);
  /// Makes a staged file the `NAME.partial` (flushed, then renamed; a no-op otherwise). Throws ResultsError.
  void publish();
  /// Reopens the NAME.partial that an interrupted study left, to go on writing it. Throws ResultsError.
  [[nodiscard]] static ResultsFile reopen(std::filesystem::path final_path);
  ResultsFile(ResultsFile&&) noexcept = default;
  ResultsFile& operator=(ResultsFile&&) noexcept = default;
  ~ResultsFile() = default;

  /// The root group "/", where the study's groups and datasets go. Throws after commit().
  hdf5::File& root();
  /// Pushes all rows written so far to the operating system; call it after each streamed chunk so that a
  /// crash loses at most the rows since the last flush.
  void flush();
  /// Writes end_time_utc, flushes, closes, syncs to disk and renames NAME.partial to NAME. Objects still
  /// open (tables, groups) must not be written afterwards. Throws ResultsError; then the .partial stays.
  void commit();

  [[nodiscard]] bool committed() const noexcept { return committed_; }
  [[nodiscard]] const std::filesystem::path& final_path() const noexcept { return final_path_; }
  [[nodiscard]] const std::filesystem::path& partial_path() const noexcept { return partial_path_; }
  /// NAME + ".partial", e.g. "results.h5" -> "results.h5.partial".
  static std::filesystem::path partial_path_for(const std::filesystem::path& final_path);
  /// NAME.partial.new: where a staged file is laid out before publish().
  static std::filesystem::path staged_path_for(const std::filesystem::path& final_path);

  /// The value of the root attribute `format`, and its version, raised when the layout changes incompatibly.
  static constexpr const char* format_name = "seacable-results";
  static constexpr int format_version = 1;

 private:
  ResultsFile() = default;
  std::filesystem::path final_path_;
  std::filesystem::path partial_path_;
  std::filesystem::path disk_path_;  ///< where the file is now: partial_path_, or the staged name
  std::optional<hdf5::File> file_;
  bool committed_ = false;
};

}  // namespace seacable::io
