// SPDX-License-Identifier: MIT
// Checks of the hanging line's static elongation against adaptive quadrature of its strain.
#include <algorithm>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>
#include <cmath>
#include <utility>
#include <vector>

#include "reference/static_elongation.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using seacable::reference::StrainTensionPoint;

namespace {

/// Adaptive Gauss-Kronrod (15 points) on [0, L], to 1e-13 relative.
template <class F>
double quadrature(F f, double length) {
  return boost::math::quadrature::gauss_kronrod<double, 15>::integrate(f, 0.0, length, 20, 1e-13);
}

/// A stiffening fibre rope, in the style of seacable's input: (strain, tension N) from (0, 0).
const std::vector<StrainTensionPoint> kRope{{0.0, 0.0}, {0.01, 1.0e5}, {0.02, 4.0e5}, {0.03, 9.0e5}};

}  // namespace

TEST_CASE("static elongation: the linear line against quadrature", "[reference]") {
  const double length = 100.0, w = 60.0, ea = 1.57e7;
  const double payload = GENERATE(0.0, 4.9e3);
  const double exact = seacable::reference::hanging_elongation(length, payload, w, ea);
  const double numeric =
      quadrature([&](double s) { return seacable::reference::hanging_tension(s, payload, w) / ea; }, length);
  CHECK_THAT(exact, WithinRel(numeric, 1e-13));
  CHECK_THAT(seacable::reference::hanging_tension(length, payload, w),
             WithinRel(payload + w * length, 1e-15));
  // A buoyant line under a heavy payload: tension falls upwards, the same formula.
  CHECK_THAT(seacable::reference::hanging_elongation(length, 1e4, -50.0, ea),
             WithinRel((1e4 * length - 25.0 * length * length) / ea, 1e-14));
  CHECK_THROWS_AS(seacable::reference::hanging_elongation(length, 1e3, -50.0, ea), std::domain_error);
  // The lumped chain with half a segment's weight on the bottom node: segment j carries T at its midpoint.
  const int segments = 7;
  const double l = length / segments;
  double chain = 0.0, tension = payload + 0.5 * w * l;
  for (int j = 0; j < segments; ++j, tension += w * l)
    chain += tension * l / ea;
  CHECK_THAT(chain, WithinRel(exact, 1e-14));
}

TEST_CASE("static elongation: a tabulated curve against quadrature", "[reference]") {
  const double length = 200.0;
  // Tensions reach the second, third and fourth pieces and beyond the table (extrapolated); w = 0 is one
  // piece, and a buoyant line has its tension falling upwards.
  const auto [payload, w] = GENERATE(std::pair{5.0e4, 1.0e3}, std::pair{3.0e5, 4.0e3}, std::pair{2.0e5, 0.0},
                                     std::pair{8.0e5, -2.0e3}, std::pair{0.0, 500.0});
  INFO("payload " << payload << ", w " << w);
  const double exact = seacable::reference::hanging_elongation_tabulated(kRope, length, payload, w);
  // Split at the kinks, where the integrand's slope jumps, so that the quadrature converges fully.
  std::vector<double> s{0.0, length};
  if (w != 0.0)
    for (const auto& p : kRope)
      if (const double sk = (p[1] - payload) / w; sk > 0.0 && sk < length) s.push_back(sk);
  std::sort(s.begin(), s.end());
  double numeric = 0.0;
  for (std::size_t k = 1; k < s.size(); ++k)
    numeric += boost::math::quadrature::gauss_kronrod<double, 15>::integrate(
        [&](double u) {
          return seacable::reference::strain_at_tension(kRope,
                                                        seacable::reference::hanging_tension(u, payload, w));
        },
        s[k - 1], s[k], 20, 1e-13);
  CHECK_THAT(exact, WithinRel(numeric, 1e-13));
}

TEST_CASE("static elongation: a straight tabulated curve is the linear line", "[reference]") {
  const double ea = 1.57e7, length = 100.0, payload = 4.9e3, w = 60.0;
  // The table ends at 1e3 N, below the line's tensions: the extrapolation carries the rest.
  const std::vector<StrainTensionPoint> linear{{0.0, 0.0}, {1e3 / ea, 1e3}};
  CHECK_THAT(seacable::reference::hanging_elongation_tabulated(linear, length, payload, w),
             WithinRel(seacable::reference::hanging_elongation(length, payload, w, ea), 1e-14));
  // Interpolation hits the table's points and is linear between them.
  CHECK_THAT(seacable::reference::strain_at_tension(kRope, 4.0e5), WithinRel(0.02, 1e-15));
  CHECK_THAT(seacable::reference::strain_at_tension(kRope, 2.5e5), WithinRel(0.015, 1e-15));
  CHECK_THAT(seacable::reference::strain_at_tension(kRope, 1.4e6), WithinRel(0.04, 1e-15));
  CHECK_THAT(seacable::reference::strain_at_tension(kRope, 0.0), WithinAbs(0.0, 1e-18));
}
