// SPDX-License-Identifier: MIT
// What several wave tests share: their gravity and a directionally spread sea to evaluate.
#pragma once

#include <cstddef>
#include <memory>

#include "seacable/waves/jonswap.hpp"
#include "seacable/waves/random_sea.hpp"

namespace seacable::testing {

/// The gravity the wave tests' reference values are computed with (m/s^2).
inline constexpr double g = 9.81;

/// A 3-hour JONSWAP sea (Hs 4 m, Tp 10 s, gamma 3.3) spread cos-2s (s = 4) about 0.7 rad, realised with
/// the given number of components for the given depth.
inline waves::WaveComponents spread_sea(double depth, std::size_t components) {
  waves::Discretisation d;
  d.components = components;
  d.duration = 10800.0;
  const waves::RandomSea sea(std::make_shared<waves::Jonswap>(4.0, 10.0, 3.3),
                             waves::Spreading(waves::SpreadingKind::cos_2s, 4.0), 0.7, d, depth, g);
  return sea.realise({3, 0, 1, 0});
}

}  // namespace seacable::testing
