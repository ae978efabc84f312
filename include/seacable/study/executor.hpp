// SPDX-License-Identifier: MIT
// Running many independent runs on all ranks and threads: dynamic scheduling from a counter on rank 0,
// results streamed back to rank 0 as they finish. The batch API that studies, envelopes and optimisers
// call (docs/study-driver.md).
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include "seacable/study/parallel.hpp"
#include "seacable/study/plan.hpp"
#include "seacable/study/run_row.hpp"

namespace seacable::study {

/// One run: safe to call from many threads at once, and never throwing (a run that fails is a row with
/// status failed). It should return soon after `cancel` becomes true, with a row left pending: a
/// pending row is dropped, and the run counts as not done.
using RunFunction = std::function<RunRow(const RunSpec& run, const std::atomic<bool>& cancel)>;

/// Receives each finished run on rank 0, on the driver thread only: its position in the submitted list
/// and its row. Rows arrive in completion order, which varies; the rows themselves do not.
using RowSink = std::function<void(std::size_t index, const RunRow& row)>;

struct ExecutorOptions {
  int threads = 1;  ///< worker threads per rank, each running whole runs
  /// Polled by each rank's driver thread; once true, no run starts, runs in flight are cancelled, and
  /// every rank returns after handing over what had finished.
  std::function<bool()> stop_requested{};
  /// Called on rank 0's driver thread as results arrive, at most every `progress_interval` s.
  std::function<void(std::int64_t done, std::int64_t total)> on_progress{};
  double progress_interval = 0.5;  ///< s
};

struct ExecutionSummary {
  std::int64_t completed = 0;   ///< runs whose rows reached the sink (rank 0)
  bool stopped = false;         ///< stop_requested ended it early
  double seconds = 0.0;         ///< wall time of the whole call
  double driver_seconds = 0.0;  ///< rank 0's driver thread busy (scheduling, messages, the sink), not idle
};

/// Collective: every rank calls it with the same `runs`. Rank 0 hands out chunks of the list, larger
/// while much work remains and down to one run at the end (guided scheduling: runs differ in cost by
/// factors of 10), to the other ranks on request and to its own workers; each rank's driver thread
/// (the calling thread, the only one that talks MPI) keeps its workers fed and sends their rows to rank
/// 0 as they finish. Rank 0 works too. Results do not depend on ranks, threads or order.
ExecutionSummary execute(const MpiSession& mpi, std::span<const RunSpec> runs, const RunFunction& run,
                         const RowSink& sink, const ExecutorOptions& options);

/// The batch API: runs `runs` and returns their rows in the order given, on every rank (so that an
/// optimiser or an envelope search running on every rank takes the same next step everywhere). Runs not
/// finished because of a stop come back pending.
[[nodiscard]] std::vector<RunRow> submit(const MpiSession& mpi, std::span<const RunSpec> runs,
                                         const RunFunction& run, const ExecutorOptions& options = {});

}  // namespace seacable::study
