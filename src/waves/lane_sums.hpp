// SPDX-License-Identifier: MIT
// What the wave kernels share so that every instruction-set variant gives the same bits: the variants
// themselves and sums over components in fixed lanes.
#pragma once

#include <cstddef>

namespace seacable::waves::detail {

// The kernels are compiled for AVX-512, AVX2 + FMA and baseline x86-64, chosen once at load time for the
// machine (as glibc chooses its own sin and cos): 2 to 4 times faster than baseline SSE2. On one machine
// the same variant always runs, and the sums are written so that every variant gives the same bits (see
// `lanes` below): results depend neither on threads and ranks nor on the machine. The sanitizer build,
// which checks correctness rather than speed, keeps the baseline only (no ifunc resolvers).
#if defined(__x86_64__) && defined(__GNUC__) && !defined(__clang__) && !defined(__SANITIZE_ADDRESS__)
#define SEACABLE_VECTOR_CLONES __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define SEACABLE_VECTOR_CLONES
#endif

// Sums over components keep `lanes` partial sums, component j always in partial sum j % lanes, added in
// a fixed order at the end. Every operation is then an IEEE operation on one lane (ISO C++ mode contracts
// no a * b + c into an FMA), so the AVX-512, AVX2 and baseline builds give the same bits: a sea is
// identical on every machine of a cluster, not only on every thread. (`omp simd reduction` would let each
// build reassociate the sum by its own vector width.)
inline constexpr std::size_t lanes = 8;

/// The fixed-order total of `lanes` partial sums.
inline double total(const double (&partial)[lanes]) {
  return ((partial[0] + partial[1]) + (partial[2] + partial[3])) +
         ((partial[4] + partial[5]) + (partial[6] + partial[7]));
}

/// sum a_j b_j over j < n, in fixed lanes.
double dot_kernel(std::size_t n, const double* a, const double* b);

}  // namespace seacable::waves::detail
