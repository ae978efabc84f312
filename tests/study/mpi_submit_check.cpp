// SPDX-License-Identifier: MIT
// The batch API under MPI (run with mpirun -np 3 by ctest): study::submit returns every row, in the order
// submitted, identical on every rank, twice in a row (an optimiser calls it repeatedly). Exits 1 on any
// mismatch; prints what it checked.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <thread>

#include "seacable/study/executor.hpp"

using namespace seacable;

int main(int argc, char** argv) {
  study::MpiSession mpi(argc, argv);
  int failures = 0;
  for (int batch = 0; batch < 2; ++batch) {
    std::vector<study::RunSpec> runs;
    for (std::int64_t i = 0; i < 97; ++i)
      runs.push_back({i + 1000 * batch, i / 4, i / 8, (i / 4) % 2, i % 4});
    const study::RunFunction run = [](const study::RunSpec& r, const std::atomic<bool>&) {
      // Costs that differ by a factor of 10, so that ranks finish out of order.
      std::this_thread::sleep_for(std::chrono::microseconds(100 * (1 + (r.run_id * 7) % 10)));
      study::RunRow row;
      row.status = static_cast<std::int32_t>(study::RunState::ok);
      row.run_id = r.run_id;
      row.metrics.top_tension_max = std::sin(static_cast<double>(r.run_id));
      return row;
    };
    study::ExecutorOptions options;
    options.threads = 2;
    const auto rows = study::submit(mpi, runs, run, options);
    for (std::size_t i = 0; i < runs.size(); ++i)
      if (rows[i].run_id != runs[i].run_id ||
          rows[i].metrics.top_tension_max != std::sin(static_cast<double>(runs[i].run_id)))
        ++failures;
    // Every rank holds the same bytes: compare a checksum with rank 0's.
    std::uint64_t sum = 0;
    for (const auto& r : rows) {
      std::uint64_t bits = 0;
      std::memcpy(&bits, &r.metrics.top_tension_max, sizeof bits);
      sum = sum * 1099511628211ULL + bits + static_cast<std::uint64_t>(r.run_id);
    }
    std::uint64_t root = sum;
    MPI_Bcast(&root, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    if (root != sum) ++failures;
  }
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (mpi.rank() == 0)
    std::printf("mpi_submit_check: %d ranks, 2 batches of 97 runs: %s\n", mpi.size(),
                total == 0 ? "ok" : "MISMATCH");
  return total == 0 ? 0 : 1;
}
