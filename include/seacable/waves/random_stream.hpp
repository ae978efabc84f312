// SPDX-License-Identifier: MIT
// Counter-based random numbers (Random123 Philox4x64-10) keyed by what a realisation is, never by who runs
// it.
#pragma once

#include <array>
#include <cstdint>

namespace seacable::waves {

/// What identifies a random sea. The same key gives the same numbers on any thread, rank or machine, in
/// any order: there is no generator state, only a function of (key, counter).
struct RealisationKey {
  std::uint64_t study_seed = 0;   ///< one per study
  std::uint64_t sea_state = 0;    ///< index of the sea state in the study
  std::uint64_t realisation = 0;  ///< index of the realisation of that sea state
  /// 0 when every design variant meets the same seas (common random numbers, the default); the design
  /// index + 1 when the user decorrelates designs, so that each design draws its own seas.
  std::uint64_t design = 0;
};

/// Which use a draw is for, so that adding one use never shifts the numbers of another.
enum class RandomStream : std::uint64_t { wave_components = 1 };

/// Four independent uniform numbers in [0, 1) for item `index` of `stream` of the realisation `key`:
/// Philox4x64-10 with key (study_seed, design) on counter (sea_state, realisation, stream, index), each
/// 64-bit output turned into a double by its top 53 bits. Exact integer arithmetic: bit-identical everywhere.
[[nodiscard]] std::array<double, 4> uniforms(const RealisationKey& key, RandomStream stream,
                                             std::uint64_t index);

}  // namespace seacable::waves
