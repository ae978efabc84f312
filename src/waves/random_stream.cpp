// SPDX-License-Identifier: MIT
// Philox4x64-10 draws for a realisation key (Random123 stays private to this file).
#include "seacable/waves/random_stream.hpp"

#include <Random123/philox.h>

namespace seacable::waves {

std::array<double, 4> uniforms(const RealisationKey& key, RandomStream stream, std::uint64_t index) {
  using Philox = r123::Philox4x64;
  const Philox::key_type k = {{key.study_seed, key.design}};
  const Philox::ctr_type c = {{key.sea_state, key.realisation, static_cast<std::uint64_t>(stream), index}};
  const Philox::ctr_type r = Philox()(c, k);
  std::array<double, 4> u{};
  for (int i = 0; i < 4; ++i)
    u[i] = static_cast<double>(r[i] >> 11) * 0x1.0p-53;  // 53 random bits: exactly representable, in [0, 1)
  return u;
}

}  // namespace seacable::waves
