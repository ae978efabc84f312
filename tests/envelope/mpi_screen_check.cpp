// SPDX-License-Identifier: MIT
// A screened envelope search under MPI (ctest runs it with mpirun -np 2, two threads each): on every rank
// the same sea states, the same analysis per run and the same figures, bit for bit, as one process with
// one thread finds, on the real lift of tests/data/good/envelope_small.toml with analysis = "screen".
// Exits 1 on any mismatch; prints what it checked.
#include <mpi.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "seacable/io/envelope_runs.hpp"
#include "seacable/io/load_study.hpp"
#include "seacable/study/digest.hpp"

using namespace seacable;

namespace {

/// FNV-1a over every run's analysis and figures and every cell's limit.
std::uint64_t checksum(const envelope::SearchResult& r) {
  study::Digest digest;
  for (const auto& c : r.cells) {
    digest.mix(&c.last_pass, sizeof c.last_pass);
    digest.mix(&c.first_fail, sizeof c.first_fail);
  }
  for (const auto& st : r.sea_states)
    for (const auto& run : st.runs) {
      digest.mix(&run.analysis, sizeof run.analysis);
      digest.mix(&run.sea_seed, sizeof run.sea_seed);
      digest.mix(&run.metrics, sizeof run.metrics);
    }
  return digest.value();
}

std::int64_t time_domain_runs(const envelope::SearchResult& r) {
  std::int64_t n = 0;
  for (const auto& st : r.sea_states)
    for (const auto& run : st.runs)
      n += run.analysis == static_cast<std::int32_t>(study::RunAnalysis::time);
  return n;
}

}  // namespace

int main(int argc, char** argv) {
  study::MpiSession mpi(argc, argv);
  const std::string path = std::string(SEACABLE_TEST_DATA) + "/good/envelope_small.toml";
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string table = "[simulation]\n";
  s.insert(s.find(table) + table.size(), "analysis = \"screen\"\nscreen_margin = 0.25\n");
  const auto input = io::parse_study(s, path);
  const study::Plan plan(input.study);
  const auto settings = io::envelope_settings(input, plan);
  const auto run = io::envelope_run_function(input, plan);
  study::ExecutorOptions options;
  options.threads = argc > 1 ? std::atoi(argv[1]) : 2;
  const auto result = envelope::search(mpi, settings, run, options);
  int failures = 0;
  std::uint64_t mine = checksum(result), root = mine;
  MPI_Bcast(&root, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  if (root != mine) ++failures;
  if (mpi.rank() == 0) {
    const study::MpiSession one;
    study::ExecutorOptions single;
    single.threads = 1;
    if (checksum(envelope::search(one, settings, run, single)) != mine) ++failures;
  }
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (mpi.rank() == 0)
    std::printf("mpi_screen_check: %d ranks x %d threads, %lld runs, %lld in the time domain: %s\n",
                mpi.size(), options.threads, static_cast<long long>(result.runs),
                static_cast<long long>(time_domain_runs(result)), total == 0 ? "ok" : "MISMATCH");
  return total == 0 ? 0 : 1;
}
