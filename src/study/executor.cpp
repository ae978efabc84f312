// SPDX-License-Identifier: MIT
// The scheduler: a driver thread per rank (OpenMP thread 0, the only one that calls MPI) and worker
// threads that run whole runs. Rank 0 owns the counter of the next run to hand out.
#include "seacable/study/executor.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#ifdef SEACABLE_WITH_MPI
#include <mpi.h>
#endif

namespace seacable::study {
namespace {

using Clock = std::chrono::steady_clock;

/// A finished run as it travels: its position in the submitted list and its row.
struct Completed {
  std::uint64_t index = 0;
  RunRow row{};
};

/// What a rank's driver and workers share: the runs queued on this rank and the rows finished.
class LocalWork {
 public:
  /// Worker side: the next run, waiting for one; nothing once the rank has no more work.
  std::optional<std::uint64_t> take() {
    std::unique_lock lock(mutex_);
    ready_.wait(lock, [&] { return !queue_.empty() || exhausted_; });
    if (queue_.empty()) return std::nullopt;
    const auto index = queue_.front();
    queue_.pop_front();
    ++busy_;
    return index;
  }
  void complete(std::uint64_t index, const RunRow& row) {
    {
      const std::lock_guard lock(mutex_);
      completed_.push_back({index, row});
      --busy_;
    }
    finished_.notify_one();
  }

  /// Driver side.
  void push(std::uint64_t first, std::uint64_t count) {
    {
      const std::lock_guard lock(mutex_);
      for (std::uint64_t i = 0; i < count; ++i)
        queue_.push_back(first + i);
    }
    ready_.notify_all();
  }
  /// No more work will come; with `drop_queued`, what is queued is dropped too (a stop).
  void close(bool drop_queued) {
    {
      const std::lock_guard lock(mutex_);
      exhausted_ = true;
      if (drop_queued) queue_.clear();
    }
    ready_.notify_all();
  }
  [[nodiscard]] std::size_t queued() {
    const std::lock_guard lock(mutex_);
    return queue_.size();
  }
  /// Moves the finished rows into `out`, first waiting up to `wait` for one.
  void drain(std::vector<Completed>& out, std::chrono::microseconds wait) {
    std::unique_lock lock(mutex_);
    if (completed_.empty()) finished_.wait_for(lock, wait, [&] { return !completed_.empty(); });
    out.insert(out.end(), completed_.begin(), completed_.end());
    completed_.clear();
  }
  /// True once nothing is queued, running or waiting to be drained.
  [[nodiscard]] bool idle() {
    const std::lock_guard lock(mutex_);
    return queue_.empty() && busy_ == 0 && completed_.empty();
  }

 private:
  std::mutex mutex_;
  std::condition_variable ready_, finished_;
  std::deque<std::uint64_t> queue_;
  std::vector<Completed> completed_;
  bool exhausted_ = false;
  int busy_ = 0;
};

RunRow guarded_run(const RunFunction& run, const RunSpec& spec, const std::atomic<bool>& cancel) {
  try {
    return run(spec, cancel);
  } catch (const std::exception& e) {
    RunRow row;
    row.status = static_cast<std::int32_t>(RunState::failed);
    row.attempt = 1;
    row.run_id = spec.run_id, row.case_id = spec.case_id, row.design = spec.design;
    row.sea_state = spec.sea_state, row.realisation = spec.realisation;
    std::strncpy(row.message, e.what(), sizeof(row.message) - 1);
    return row;
  }
}

/// Guided scheduling: a share of what is left per request, so that the last chunks are single runs.
std::uint64_t chunk_size(std::uint64_t remaining, int total_workers) {
  const auto share = remaining / (2 * static_cast<std::uint64_t>(std::max(1, total_workers)));
  return std::clamp<std::uint64_t>(share, 1, 256);
}

/// How long a driver thread sleeps between polls for messages from other ranks: from min_wait, doubling
/// while nothing comes, up to max_wait; with one rank it only wakes for local completions and stops.
constexpr std::chrono::microseconds min_wait{100}, max_wait{2000}, single_rank_wait{20000};

#ifdef SEACABLE_WITH_MPI
enum Tag : int { tag_request = 101, tag_chunk, tag_results, tag_done, tag_stop, tag_finish };
#endif

/// The driver loop of one rank. `deliver` hands rows to the sink on rank 0.
class Driver {
 public:
  Driver(const MpiSession& mpi, std::span<const RunSpec> runs, const RowSink& sink,
         const ExecutorOptions& options, LocalWork& local, std::atomic<bool>& cancel, int workers)
      : mpi_(mpi),
        runs_(runs),
        sink_(sink),
        options_(options),
        local_(local),
        cancel_(cancel),
        workers_(workers) {}

  ExecutionSummary run(const RunFunction& run_function) {
    const auto start = Clock::now();
    if (mpi_.rank() == 0)
      lead(run_function);
    else
      follow(run_function);
    summary_.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return summary_;
  }

 private:
  [[nodiscard]] bool stop_now() const { return options_.stop_requested && options_.stop_requested(); }

  /// With no worker thread (OpenMP gave only one), the driver runs one queued run itself per turn.
  void work_inline(const RunFunction& run_function) {
    if (workers_ > 0) return;
    if (const auto index = local_.queued() > 0 ? local_.take() : std::nullopt)
      local_.complete(*index, guarded_run(run_function, runs_[*index], cancel_));
  }

  void deliver(const Completed& c) {
    if (c.row.status == static_cast<std::int32_t>(RunState::pending)) return;  // cancelled: not done
    sink_(static_cast<std::size_t>(c.index), c.row);
    ++summary_.completed;
  }

  void progress() {
    if (!options_.on_progress) return;
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - last_progress_).count() < options_.progress_interval) return;
    last_progress_ = now;
    options_.on_progress(summary_.completed, static_cast<std::int64_t>(runs_.size()));
  }

  void lead(const RunFunction& run_function) {
    const std::uint64_t total = runs_.size();
    const int ranks = mpi_.size();
    const int total_workers = std::max(1, workers_) * ranks;
    std::uint64_t next = 0;
    int followers_done = 0;
    bool stopping = false;
    std::vector<Completed> batch;
    follower_done_.assign(static_cast<std::size_t>(ranks), 0);
    last_progress_ = Clock::now();
    auto wait = min_wait;
    while (true) {
      const auto busy_start = Clock::now();
      if (!stopping && stop_now()) {
        stopping = true;
        summary_.stopped = true;
        next = total;
        cancel_.store(true);
        local_.close(true);
#ifdef SEACABLE_WITH_MPI
        for (int r = 1; r < ranks; ++r)
          if (!follower_done_[static_cast<std::size_t>(r)])  // a finished rank has been told to exit
            MPI_Send(nullptr, 0, MPI_BYTE, r, tag_stop, MPI_COMM_WORLD);
#endif
      }
      // Rank 0's own queue is topped up like any rank's: a run per worker plus a guided chunk, so that
      // short runs do not wait for the driver to wake between them, and single runs at the end.
      if (next < total) {
        const std::size_t target =
            static_cast<std::size_t>(std::max(1, workers_)) + chunk_size(total - next, total_workers);
        const std::size_t queued = local_.queued();
        if (queued < target) {
          const std::uint64_t count = std::min<std::uint64_t>(target - queued, total - next);
          local_.push(next, count);
          next += count;
        }
      }
      if (next >= total && !stopping) local_.close(false);
      bool active = false;
#ifdef SEACABLE_WITH_MPI
      if (ranks > 1) active = serve(next, total, total_workers, followers_done);
#else
      (void)total_workers;
#endif
      work_inline(run_function);
      batch.clear();
      summary_.driver_seconds += std::chrono::duration<double>(Clock::now() - busy_start).count();
      // Local completions wake the driver at once; only messages from other ranks need polling, and
      // less often while none come (every wake-up takes a little of a core from the workers).
      local_.drain(batch, ranks > 1 ? wait : single_rank_wait);
      active = active || !batch.empty();
      wait = active ? min_wait : std::min(2 * wait, max_wait);
      const auto deliver_start = Clock::now();
      for (const auto& c : batch)
        deliver(c);
      if (!batch.empty()) progress();
      summary_.driver_seconds += std::chrono::duration<double>(Clock::now() - deliver_start).count();
      if (next >= total && followers_done == ranks - 1 && local_.idle()) break;
    }
  }

#ifdef SEACABLE_WITH_MPI
  /// Answers every message waiting on rank 0: chunk requests, results, and ranks that are done. Returns
  /// whether there was any.
  bool serve(std::uint64_t& next, std::uint64_t total, int total_workers, int& followers_done) {
    bool any = false;
    while (true) {
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      if (flag == 0) return any;
      any = true;
      const int source = status.MPI_SOURCE;
      if (status.MPI_TAG == tag_request) {
        MPI_Recv(nullptr, 0, MPI_BYTE, source, tag_request, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        const std::uint64_t count =
            next < total ? std::min(total - next, chunk_size(total - next, total_workers)) : 0;
        const std::uint64_t chunk[2] = {next, count};
        next += count;
        MPI_Send(chunk, 2, MPI_UINT64_T, source, tag_chunk, MPI_COMM_WORLD);
      } else if (status.MPI_TAG == tag_results) {
        int bytes = 0;
        MPI_Get_count(&status, MPI_BYTE, &bytes);
        std::vector<Completed> rows(static_cast<std::size_t>(bytes) / sizeof(Completed));
        MPI_Recv(rows.data(), bytes, MPI_BYTE, source, tag_results, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        for (const auto& c : rows)
          deliver(c);
        progress();
      } else if (status.MPI_TAG == tag_done) {
        MPI_Recv(nullptr, 0, MPI_BYTE, source, tag_done, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
        ++followers_done;
        follower_done_[static_cast<std::size_t>(source)] = 1;
        // The last message to that rank: after it, nothing of ours is left for it to receive.
        MPI_Send(nullptr, 0, MPI_BYTE, source, tag_finish, MPI_COMM_WORLD);
      } else {
        throw std::logic_error("study scheduler: unexpected message tag " + std::to_string(status.MPI_TAG));
      }
    }
  }
#endif

  void follow([[maybe_unused]] const RunFunction& run_function) {
#ifdef SEACABLE_WITH_MPI
    bool requested = false, exhausted = false, stopping = false;
    std::vector<Completed> batch;
    while (true) {
      if (!stopping && stop_now()) stopping = true;
      int flag = 0;
      MPI_Status status;
      MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      while (flag != 0) {
        if (status.MPI_TAG == tag_chunk) {
          std::uint64_t chunk[2] = {0, 0};
          MPI_Recv(chunk, 2, MPI_UINT64_T, 0, tag_chunk, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          requested = false;
          if (chunk[1] == 0) exhausted = true;
          if (!stopping) local_.push(chunk[0], chunk[1]);
        } else if (status.MPI_TAG == tag_stop) {
          MPI_Recv(nullptr, 0, MPI_BYTE, 0, tag_stop, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
          stopping = true;
        } else {
          throw std::logic_error("study scheduler: unexpected message tag " + std::to_string(status.MPI_TAG));
        }
        MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &status);
      }
      if (stopping && !summary_.stopped) {
        summary_.stopped = true;
        cancel_.store(true);
        local_.close(true);
      }
      if (exhausted && !stopping) local_.close(false);
      // Ask ahead: a new chunk is on its way before the workers run dry.
      if (!requested && !exhausted && !stopping &&
          local_.queued() < static_cast<std::size_t>(std::max(1, workers_))) {
        MPI_Send(nullptr, 0, MPI_BYTE, 0, tag_request, MPI_COMM_WORLD);
        requested = true;
      }
      work_inline(run_function);
      batch.clear();
      // Awaiting a chunk, poll often; otherwise only a stop can come, and local completions wake us.
      local_.drain(batch, requested ? min_wait : max_wait);
      if (!batch.empty())
        MPI_Send(batch.data(), static_cast<int>(batch.size() * sizeof(Completed)), MPI_BYTE, 0, tag_results,
                 MPI_COMM_WORLD);
      // Done once no request is in flight (its answer would be left unreceived) and nothing is left here.
      if ((exhausted || stopping) && !requested && local_.idle()) break;
    }
    MPI_Send(nullptr, 0, MPI_BYTE, 0, tag_done, MPI_COMM_WORLD);
    // Until rank 0's finish, a stop it sent before it saw our done may still arrive.
    while (true) {
      MPI_Status status;
      MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &status);
      MPI_Recv(nullptr, 0, MPI_BYTE, 0, status.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (status.MPI_TAG == tag_finish) break;
    }
#endif
  }

  const MpiSession& mpi_;
  std::span<const RunSpec> runs_;
  const RowSink& sink_;
  const ExecutorOptions& options_;
  LocalWork& local_;
  std::atomic<bool>& cancel_;
  int workers_;
  ExecutionSummary summary_;
  Clock::time_point last_progress_{};
  std::vector<char> follower_done_;  ///< rank 0: which ranks have said they are done
};

}  // namespace

ExecutionSummary execute(const MpiSession& mpi, std::span<const RunSpec> runs, const RunFunction& run,
                         const RowSink& sink, const ExecutorOptions& options) {
  LocalWork local;
  std::atomic<bool> cancel{false};
  ExecutionSummary summary;
  std::exception_ptr failure;
  const int requested = std::max(1, options.threads);
  omp_set_dynamic(0);
  // Thread 0 drives (and is the thread MPI was initialised on); the others work.
#pragma omp parallel num_threads(requested + 1)
  {
    const int workers = omp_get_num_threads() - 1;
    if (omp_get_thread_num() == 0) {
      try {
        Driver driver(mpi, runs, sink, options, local, cancel, workers);
        summary = driver.run(run);
      } catch (...) {
        failure = std::current_exception();
        cancel.store(true);
        local.close(true);
      }
    } else {
      while (const auto index = local.take())
        local.complete(*index, guarded_run(run, runs[*index], cancel));
    }
  }
  if (failure) std::rethrow_exception(failure);
  return summary;
}

std::vector<RunRow> submit(const MpiSession& mpi, std::span<const RunSpec> runs, const RunFunction& run,
                           const ExecutorOptions& options) {
  std::vector<RunRow> rows(runs.size());
  execute(
      mpi, runs, run, [&](std::size_t index, const RunRow& row) { rows[index] = row; }, options);
#ifdef SEACABLE_WITH_MPI
  if (mpi.size() > 1 && !rows.empty())
    MPI_Bcast(rows.data(), static_cast<int>(rows.size() * sizeof(RunRow)), MPI_BYTE, 0, MPI_COMM_WORLD);
#endif
  return rows;
}

}  // namespace seacable::study
