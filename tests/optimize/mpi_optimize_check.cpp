// SPDX-License-Identifier: MIT
// The optimiser under MPI (run with mpirun -np 1, 2 and 3 by ctest, threads per rank from argv): on every
// rank the same history, bit for bit, as one process with one thread finds, and the quadratic's
// constrained optimum. Exits 1 on any mismatch; prints what it checked.
#include <mpi.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "analytic_problem.hpp"
#include "seacable/study/digest.hpp"

using namespace seacable;
using namespace seacable::optimize;

namespace {

/// FNV-1a over every evaluated design and figure.
std::uint64_t checksum(const Result& r) {
  study::Digest digest;
  for (const auto* list : {&r.history, &r.validation})
    for (const auto& e : *list) {
      digest.mix(e.x.data(), e.x.size() * sizeof(double));
      digest.mix(&e.objective, sizeof e.objective);
      digest.mix(e.constraints.data(), e.constraints.size() * sizeof(double));
      digest.mix(&e.start, sizeof e.start);
      digest.mix(&e.design, sizeof e.design);
      digest.mix(&e.round, sizeof e.round);
    }
  digest.mix(&r.best, sizeof r.best);
  digest.mix(r.design_best.data(), r.design_best.size() * sizeof(std::int64_t));
  return digest.value();
}

}  // namespace

int main(int argc, char** argv) {
  study::MpiSession mpi(argc, argv);
  auto settings = testing::analytic_settings(true);
  settings.problem.starts = 2;
  settings.problem.stopping.max_evaluations = 200;
  study::ExecutorOptions options;
  options.threads = argc > 1 ? std::atoi(argv[1]) : 1;  // worker threads per rank
  // Two discrete cases as well: the second optimises x0 alone, x1 held at its start (-2), so that its
  // optimum is x0 = 1 (the constraint x0 + x1 <= 2 is then slack).
  auto cases = settings;
  cases.designs = 2;
  cases.active_variables = {{1, 1}, {1, 0}};
  cases.constraint_limits = {{2.0, 2.0}};
  int failures = 0;
  Result with_cases;  // for the summary line
  for (const auto* s : {&settings, &cases}) {
    const auto result = run(mpi, *s, testing::quadratic_run, options);
    const auto& best = result.history.at(static_cast<std::size_t>(result.design_best.at(0)));
    // The optimum of analytic_problem.hpp, to the 1e-4 of the Catch2 tests.
    if (!(std::abs(best.x[0] - 0.5) < 1e-4 && std::abs(best.x[1] - 1.5) < 1e-4)) ++failures;
    if (s == &cases) {
      const auto& second = result.history.at(static_cast<std::size_t>(result.design_best.at(1)));
      if (!(std::abs(second.x[0] - 1.0) < 1e-4 && second.x[1] == -2.0)) ++failures;
    }
    const std::uint64_t sum = checksum(result);
    std::uint64_t root = sum;
    MPI_Bcast(&root, 1, MPI_UINT64_T, 0, MPI_COMM_WORLD);
    if (root != sum) ++failures;
    if (mpi.rank() == 0) {
      const study::MpiSession one;
      study::ExecutorOptions single;
      single.threads = 1;
      if (checksum(run(one, *s, testing::quadratic_run, single)) != sum) ++failures;
    }
    if (s == &cases) with_cases = result;
  }
  const auto& result = with_cases;
  int total = 0;
  MPI_Allreduce(&failures, &total, 1, MPI_INT, MPI_SUM, MPI_COMM_WORLD);
  if (mpi.rank() == 0)
    std::printf("mpi_optimize_check: %d ranks x %d threads, %zu evaluations in %lld rounds, %lld runs: %s\n",
                mpi.size(), options.threads, result.history.size(), static_cast<long long>(result.rounds),
                static_cast<long long>(result.runs), total == 0 ? "ok" : "MISMATCH");
  return total == 0 ? 0 : 1;
}
