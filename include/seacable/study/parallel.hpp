// SPDX-License-Identifier: MIT
// The ranks of a parallel study: MPI when the program is built with it, else one rank. Only the study
// driver's main thread talks MPI (MPI_THREAD_FUNNELED); OpenMP workers never do.
#pragma once

#include <cstdint>
#include <vector>

namespace seacable::study {

/// Initialises MPI for the lifetime of the object (once per process), or does nothing without MPI.
class MpiSession {
 public:
  MpiSession(int& argc, char**& argv);
  /// One rank without touching MPI: for library callers and tests that run in a single process.
  MpiSession() = default;
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  [[nodiscard]] int rank() const noexcept { return rank_; }
  [[nodiscard]] int size() const noexcept { return size_; }
  /// Rank 0's value on every rank (a decision only rank 0 can take, such as whether its file opened).
  [[nodiscard]] std::int64_t broadcast(std::int64_t value) const;
  [[nodiscard]] std::vector<std::int64_t> broadcast(std::vector<std::int64_t> values) const;
  /// Stops every rank at once, for a fatal error on one of them (an unwritable results file).
  [[noreturn]] void abort(int code) const;

 private:
  int rank_ = 0;
  int size_ = 1;
  bool initialised_here_ = false;
};

/// Whether this build distributes runs over MPI ranks.
[[nodiscard]] bool built_with_mpi() noexcept;

}  // namespace seacable::study
