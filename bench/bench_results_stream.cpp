// SPDX-License-Identifier: MIT
// Throughput of streaming run rows into a results file: rank 0 writes every run's row, so the write rate
// bounds how short runs can be before the writer is the bottleneck. Prints a table; asserts nothing.
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "seacable/io/results_file.hpp"

namespace {
struct RunRow {
  std::int64_t run_id, case_id, realisation;
  std::uint64_t seed;
  double wall_time, max_tension, min_tension, payload_heave_std;
  const char* message;
};
}  // namespace

int main() {
  namespace fs = std::filesystem;
  const fs::path path = fs::temp_directory_path() / "seacable-bench-stream.h5";
  const auto type = seacable::io::hdf5::CompoundType<RunRow>{}
                        .add("run_id", &RunRow::run_id)
                        .add("case_id", &RunRow::case_id)
                        .add("realisation", &RunRow::realisation)
                        .add("seed", &RunRow::seed)
                        .add("wall_time", &RunRow::wall_time, "s")
                        .add("max_tension", &RunRow::max_tension, "N")
                        .add("min_tension", &RunRow::min_tension, "N")
                        .add("payload_heave_std", &RunRow::payload_heave_std, "m")
                        .add("message", &RunRow::message);
  std::printf("%12s %12s %10s %14s\n", "rows", "batch", "flush", "rows per s");
  for (const std::size_t batch : {1u, 64u, 1024u}) {
    const std::size_t total = 100000;
    seacable::io::ResultsFile file(path, {"bench", "", "bench_results_stream", "", "", 1, 1});
    auto table = file.root().create_table("runs", type);
    std::vector<RunRow> rows(batch);
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t done = 0; done < total; done += batch) {
      for (std::size_t i = 0; i < batch; ++i)
        rows[i] = {std::int64_t(done + i),
                   std::int64_t((done + i) / 20),
                   std::int64_t((done + i) % 20),
                   0x9e3779b97f4a7c15ull * (done + i),
                   1.5,
                   2.0e6,
                   1.0e5,
                   0.3,
                   "ok"};
      table.append(rows);
      file.flush();  // what the driver does after every batch, so a crash loses no finished run
    }
    file.commit();
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::printf("%12zu %12zu %10s %14.0f\n", total, batch, "each", double(total) / s);
  }
  fs::remove(path);
  return 0;
}
