// SPDX-License-Identifier: MIT
// The envelope search under MPI (run with mpirun -np 2 and -np 3 by ctest): on every rank the same cells,
// the same sea states and statistics, bit for bit, as one process with one thread finds; and every cell's
// analytic limit within hs_step. Exits 1 on any mismatch; prints what it checked.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "analytic_case.hpp"
#include "seacable/study/digest.hpp"

using namespace seacable;
using namespace seacable::envelope;

namespace {

/// FNV-1a over everything the search decided and estimated.
std::uint64_t checksum(const SearchResult& r) {
  study::Digest digest;
  for (const auto& c : r.cells) {
    digest.mix(&c.last_pass, sizeof c.last_pass);
    digest.mix(&c.first_fail, sizeof c.first_fail);
    digest.mix(&c.governing, sizeof c.governing);
    digest.mix(&c.runs, sizeof c.runs);
  }
  for (const auto& st : r.sea_states) {
    digest.mix(&st.query.hs, sizeof st.query.hs);
    digest.mix(&st.realisations, sizeof st.realisations);
    for (const auto& o : st.criteria) {
      digest.mix(&o.estimate, sizeof o.estimate);
      digest.mix(&o.low, sizeof o.low);
      digest.mix(&o.high, sizeof o.high);
    }
  }
  digest.mix(&r.rounds, sizeof r.rounds);
  return digest.value();
}

}  // namespace

int main(int argc, char** argv) {
  study::MpiSession mpi(argc, argv);
  const auto settings = testing::analytic_settings();
  study::ExecutorOptions options;
  options.threads = argc > 1 ? std::atoi(argv[1]) : 2;  // worker threads per rank
  const auto result = search(mpi, settings, testing::analytic_run, options);
  int failures = 0;
  for (const auto& c : result.cells) {
    SeaStateQuery q;
    q.design = c.design, q.tp_index = c.tp_index;
    q.heading = settings.envelope.headings[static_cast<std::size_t>(c.heading_index)];
    const double limit = std::min(testing::tension_limit / testing::gain(q), testing::event_hs(q));
    if (!(c.last_pass <= limit + 1e-9 && c.first_fail > limit - 1e-9 &&
          std::abs(c.first_fail - c.last_pass - settings.envelope.hs_step) < 1e-9))
      ++failures;
  }
  std::uint64_t mine = checksum(result), root = mine;
  MPI_Bcast(&root, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
  if (root != mine) ++failures;
  // One process, one thread, on rank 0 alone once the collective search is over.
  std::uint64_t serial = 0;
  if (mpi.rank() == 0) {
    const study::MpiSession one;
    study::ExecutorOptions single;
    single.threads = 1;
    serial = checksum(search(one, settings, testing::analytic_run, single));
    if (serial != mine) ++failures;
  }
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (mpi.rank() == 0)
    std::printf("mpi_envelope_check: %d ranks x %d threads, %zu cells, %lld rounds, %lld runs: %s\n",
                mpi.size(), options.threads, result.cells.size(), static_cast<long long>(result.rounds),
                static_cast<long long>(result.runs), total == 0 ? "ok" : "MISMATCH");
  return total == 0 ? 0 : 1;
}
