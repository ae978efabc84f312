// SPDX-License-Identifier: MIT
// MPI start-up and shut-down, compiled to nothing without MPI.
#include "seacable/study/parallel.hpp"

#include <cstdlib>
#include <stdexcept>

#ifdef SEACABLE_WITH_MPI
#include <mpi.h>
#endif
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

namespace {
/// Open MPI keeps what MPI_Init allocates until exit, in plug-ins it unloads at MPI_Finalize (so a
/// suppression by library name cannot match them): the sanitizer build leaves those allocations out of
/// its leak check, and only those.
struct MpiAllocationsAreNotOurs {
#if defined(__SANITIZE_ADDRESS__)
  MpiAllocationsAreNotOurs() {
    __lsan_disable();
  }
  ~MpiAllocationsAreNotOurs() {
    __lsan_enable();
  }
#endif
};
}  // namespace

namespace seacable::study {

bool built_with_mpi() noexcept {
#ifdef SEACABLE_WITH_MPI
  return true;
#else
  return false;
#endif
}

MpiSession::MpiSession([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef SEACABLE_WITH_MPI
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised == 0) {
    [[maybe_unused]] const MpiAllocationsAreNotOurs scope;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    if (provided < MPI_THREAD_FUNNELED) throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED");
    initialised_here_ = true;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiSession::~MpiSession() {
#ifdef SEACABLE_WITH_MPI
  if (initialised_here_) {
    [[maybe_unused]] const MpiAllocationsAreNotOurs scope;
    MPI_Finalize();
  }
#endif
}

std::int64_t MpiSession::broadcast(std::int64_t value) const {
#ifdef SEACABLE_WITH_MPI
  if (size_ > 1) MPI_Bcast(&value, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
#endif
  return value;
}

std::vector<std::int64_t> MpiSession::broadcast(std::vector<std::int64_t> values) const {
#ifdef SEACABLE_WITH_MPI
  if (size_ > 1) {
    auto n = static_cast<std::int64_t>(values.size());
    MPI_Bcast(&n, 1, MPI_INT64_T, 0, MPI_COMM_WORLD);
    values.resize(static_cast<std::size_t>(n));
    if (n > 0) MPI_Bcast(values.data(), static_cast<int>(n), MPI_INT64_T, 0, MPI_COMM_WORLD);
  }
#endif
  return values;
}

void MpiSession::abort(int code) const {
#ifdef SEACABLE_WITH_MPI
  if (size_ > 1) MPI_Abort(MPI_COMM_WORLD, code);
#endif
  std::exit(code);
}

}  // namespace seacable::study
