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

/// Calls add(j, l) for every component j < n with its lane l = j % lanes; the full blocks of `lanes`
/// components form one vectorised loop.
template <class Add>
[[gnu::always_inline]] inline void for_each_in_lanes(std::size_t n, Add&& add) {
  std::size_t j = 0;
  for (; j + lanes <= n; j += lanes) {
#pragma omp simd
    for (std::size_t l = 0; l < lanes; ++l)
      add(j + l, l);
  }
  for (std::size_t l = 0; j + l < n; ++l)
    add(j + l, l);
}

/// The partial sums, in fixed lanes, of Airy water velocity (horizontal x, y and vertical) and
/// acceleration over components: what both kernels (stateless and tracked at moving points) accumulate
/// once each has a component's depth factors.
struct KinematicsLanes {
  double uh_x[lanes] = {}, uh_y[lanes] = {}, w[lanes] = {}, ah_x[lanes] = {}, ah_y[lanes] = {},
         aw[lanes] = {};

  /// A component of a omega `a_omega`, a omega^2 `a_omega2`, horizontal and vertical depth factors fc and
  /// fs, phase psi and heading, into lane l.
  [[gnu::always_inline]] void add(std::size_t l, double a_omega, double a_omega2, double fc, double fs,
                                  double cos_psi, double sin_psi, double cos_heading, double sin_heading) {
    const double horizontal_u = a_omega * fc * cos_psi;
    const double horizontal_a = -a_omega2 * fc * sin_psi;
    uh_x[l] += horizontal_u * cos_heading;
    uh_y[l] += horizontal_u * sin_heading;
    ah_x[l] += horizontal_a * cos_heading;
    ah_y[l] += horizontal_a * sin_heading;
    w[l] -= a_omega * fs * sin_psi;
    aw[l] -= a_omega2 * fs * cos_psi;
  }

  /// Adds the totals to out = (u_x, u_y, w, a_x, a_y, a_z).
  void add_totals_to(double* out) const {
    const double sums[6] = {total(uh_x), total(uh_y), total(w), total(ah_x), total(ah_y), total(aw)};
    for (int i = 0; i < 6; ++i)
      out[i] += sums[i];
  }
};

/// sum a_j b_j over j < n, in fixed lanes.
double dot_kernel(std::size_t n, const double* a, const double* b);

}  // namespace seacable::waves::detail
